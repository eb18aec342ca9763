#pragma once
/// A DDS domain id held for the duration of a run, so parallel runs on one host never cross-talk.
/// Ids are claimed with flock() on /tmp/terrlab-domains/<id>.lock, released by the kernel when the run and
/// every participant process it started (they inherit the descriptor) have exited.
#include <optional>

namespace terrlab::dds {

class DomainLock {
 public:
  /// Claims a free id in [first, last], starting at a pid-dependent point. Throws when none is free.
  static DomainLock claim(int first = 10, int last = 229);
  /// Takes an explicit id (--domain); still locked so a parallel auto-claim skips it, but not exclusive.
  static DomainLock fixed(int id);
  DomainLock(DomainLock&& other) noexcept;
  DomainLock& operator=(DomainLock&&) = delete;
  DomainLock(const DomainLock&) = delete;
  ~DomainLock();
  int id() const { return id_; }

 private:
  DomainLock(int id, int fd) : id_(id), fd_(fd) {}
  int id_;
  int fd_;
};

}  // namespace terrlab::dds
