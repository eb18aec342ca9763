#include "terrain_nav/drift_convolution.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/LU>
#include <unsupported/Eigen/FFT>

namespace terrlab::nav {
namespace {

std::vector<double> kernel_1d(double sigma) {
  if (sigma <= 0) return {1.0};
  if (sigma < 1.0) {
    const double a = 0.5 * sigma * sigma;
    return {a, 1.0 - 2.0 * a, a};
  }
  const int h = static_cast<int>(std::ceil(4.0 * sigma));
  std::vector<double> k(static_cast<std::size_t>(2 * h + 1));
  double s = 0;
  for (int i = -h; i <= h; ++i) s += k[static_cast<std::size_t>(i + h)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= s;
  return k;
}

int fft_size(int n) {
  for (int m = n;; ++m) {
    int r = m;
    for (int f : {2, 3, 5}) {
      while (r % f == 0) r /= f;
    }
    if (r == 1) return m;
  }
}

}  // namespace

void convolve_axis(std::vector<double>& p, int count, int stride, int lines, int line_stride, double sigma) {
  const std::vector<double> k = kernel_1d(sigma);
  if (k.size() == 1) return;
  const int h = static_cast<int>(k.size() / 2);
  std::vector<double> in(static_cast<std::size_t>(count));
  for (int l = 0; l < lines; ++l) {
    const std::size_t base = static_cast<std::size_t>(l) * static_cast<std::size_t>(line_stride);
    for (int i = 0; i < count; ++i) in[static_cast<std::size_t>(i)] = p[base + static_cast<std::size_t>(i * stride)];
    for (int i = 0; i < count; ++i) {
      double s = 0;
      const int lo = std::max(0, i - h), hi = std::min(count - 1, i + h);
      for (int t = lo; t <= hi; ++t) s += k[static_cast<std::size_t>(i - t + h)] * in[static_cast<std::size_t>(t)];
      p[base + static_cast<std::size_t>(i * stride)] = s;
    }
  }
}

void convolve_separable(std::vector<double>& p, int rows, int cols, double sigma_rows, double sigma_cols) {
  convolve_axis(p, cols, 1, rows, cols, sigma_cols);   // along east, each row
  convolve_axis(p, rows, cols, cols, 1, sigma_rows);   // along north, each column
}

void convolve_fft(std::vector<double>& p, int rows, int cols, const Eigen::Matrix2d& Q) {
  const double sr = std::sqrt(std::max(Q(0, 0), 0.0)), sc = std::sqrt(std::max(Q(1, 1), 0.0));
  if (sr <= 0 && sc <= 0) return;
  const int hr = std::max(1, static_cast<int>(std::ceil(4 * sr))), hc = std::max(1, static_cast<int>(std::ceil(4 * sc)));
  const int kr = 2 * hr + 1, kc = 2 * hc + 1;
  const int R = fft_size(rows + kr - 1), C = fft_size(cols + kc - 1);
  Eigen::Matrix2d Qi = Q;
  Qi(0, 0) = std::max(Qi(0, 0), 1e-12);
  Qi(1, 1) = std::max(Qi(1, 1), 1e-12);
  Qi = Qi.inverse().eval();
  std::vector<std::complex<double>> a(static_cast<std::size_t>(R * C)), k(static_cast<std::size_t>(R * C));
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) a[static_cast<std::size_t>(i * C + j)] = p[static_cast<std::size_t>(i * cols + j)];
  }
  double ks = 0;
  for (int i = -hr; i <= hr; ++i) {
    for (int j = -hc; j <= hc; ++j) {
      const double q = Qi(0, 0) * i * i + 2 * Qi(0, 1) * i * j + Qi(1, 1) * j * j;
      const double v = std::exp(-0.5 * q);
      ks += v;
      k[static_cast<std::size_t>(((i + R) % R) * C + (j + C) % C)] += v;
    }
  }
  for (auto& v : k) v /= ks;
  Eigen::FFT<double> fft;
  auto fft2 = [&](std::vector<std::complex<double>>& x, bool inverse) {
    std::vector<std::complex<double>> line, out;
    for (int i = 0; i < R; ++i) {
      line.assign(x.begin() + i * C, x.begin() + (i + 1) * C);
      if (inverse) fft.inv(out, line); else fft.fwd(out, line);
      std::copy(out.begin(), out.end(), x.begin() + i * C);
    }
    line.resize(static_cast<std::size_t>(R));
    for (int j = 0; j < C; ++j) {
      for (int i = 0; i < R; ++i) line[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(i * C + j)];
      if (inverse) fft.inv(out, line); else fft.fwd(out, line);
      for (int i = 0; i < R; ++i) x[static_cast<std::size_t>(i * C + j)] = out[static_cast<std::size_t>(i)];
    }
  };
  fft2(a, false);
  fft2(k, false);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] *= k[i];
  fft2(a, true);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      p[static_cast<std::size_t>(i * cols + j)] = std::max(0.0, a[static_cast<std::size_t>(i * C + j)].real());
    }
  }
}

void convolve_small(std::vector<double>& p, int rows, int cols, const Eigen::Matrix2d& Q) {
  const double qnn = std::max(Q(0, 0), 0.0), qee = std::max(Q(1, 1), 0.0);
  if (qnn + qee <= 0) return;
  const int passes = std::max(1, static_cast<int>(std::ceil(qnn + qee)));
  const double nn = qnn / passes, ee = qee / passes;
  const double ne = std::clamp(0.5 * (Q(0, 1) + Q(1, 0)) / passes, -std::min(nn, ee), std::min(nn, ee));
  const double corner = 0.5 * std::abs(ne), north = 0.5 * (nn - std::abs(ne)), east = 0.5 * (ee - std::abs(ne));
  const double centre = 1.0 - 2.0 * (corner + north + east);
  // w(di, dj) for di, dj in {-1, 0, 1}: the corners (1, 1) and (-1, -1) carry a positive correlation.
  const double w[3][3] = {{ne > 0 ? corner : 0.0, north, ne < 0 ? corner : 0.0},
                          {east, centre, east},
                          {ne < 0 ? corner : 0.0, north, ne > 0 ? corner : 0.0}};
  std::vector<double> in(p.size());
  for (int pass = 0; pass < passes; ++pass) {
    in.swap(p);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        double s = 0;
        for (int di = -1; di <= 1; ++di) {
          const int si = i - di;
          if (si < 0 || si >= rows) continue;
          for (int dj = -1; dj <= 1; ++dj) {
            const int sj = j - dj;
            if (sj < 0 || sj >= cols) continue;
            s += w[di + 1][dj + 1] * in[static_cast<std::size_t>(si * cols + sj)];
          }
        }
        p[static_cast<std::size_t>(i * cols + j)] = s;
      }
    }
  }
}

void convolve_drift(std::vector<double>& p, int rows, int cols, const Eigen::Matrix2d& Qc, DriftConvolution how) {
  const bool correlated = std::abs(Qc(0, 1)) > 1e-9 * std::sqrt(Qc(0, 0) * Qc(1, 1) + 1e-300);
  const bool fft = how == DriftConvolution::kFft || (how == DriftConvolution::kAuto && correlated);
  if (!fft) {
    convolve_separable(p, rows, cols, std::sqrt(std::max(Qc(0, 0), 0.0)), std::sqrt(std::max(Qc(1, 1), 0.0)));
  } else if (std::min(Qc(0, 0), Qc(1, 1)) >= 1.0) {
    convolve_fft(p, rows, cols, Qc);
  } else {
    convolve_small(p, rows, cols, Qc);
  }
}

}  // namespace terrlab::nav
