#pragma once
/// The typed ports of a node adapter (common/node/node_main.h), without DDS: what a step reads and what it
/// writes. node_main fills Inputs from the lockstep readers and writes Outputs through the lockstep writers;
/// a unit test builds Inputs from its own vectors and reads Outputs back.
///
///   using Inputs = node::Inputs<msg::NavSolution, msg::BathyPing>;    // one reader per type, in this order
///   using Outputs = node::Outputs<msg::PositionFix>;                  // one writer per type, in this order
///   void step(const dds::StepContext& step, const Inputs& in, Outputs& out) {
///     for (const auto& s : in.get<msg::NavSolution>()) ...;            // stamped <= step.t_prev, sorted
///     out.write(fix);                                                  // stamped in (step.t_prev, step.t]
///   }
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace terrlab::node {

namespace detail {
template <class T, class... Ts>
inline constexpr bool kDistinct = (!std::is_same_v<T, Ts> && ...) && kDistinct<Ts...>;
template <class T>
inline constexpr bool kDistinct<T> = true;
template <class T, class... Ts>
inline constexpr bool kOneOf = (std::is_same_v<T, Ts> || ...);
}  // namespace detail

/// One step's input samples per type: views of vectors owned elsewhere (an absent one reads as empty).
template <class... Ts>
class Inputs {
  static_assert(sizeof...(Ts) == 0 || detail::kDistinct<Ts...>, "node::Inputs: one port per message type");

 public:
  static constexpr std::size_t kSize = sizeof...(Ts);
  Inputs() = default;
  explicit Inputs(const std::vector<Ts>&... samples) : ports_(&samples...) {}
  explicit Inputs(std::tuple<const std::vector<Ts>*...> ports) : ports_(ports) {}

  template <class T>
  const std::vector<T>& get() const {
    static_assert(detail::kOneOf<T, Ts...>, "node::Inputs::get: not an input of this adapter");
    static const std::vector<T> kNone;
    const auto* p = std::get<const std::vector<T>*>(ports_);
    return p ? *p : kNone;
  }

 private:
  std::tuple<const std::vector<Ts>*...> ports_{};
};

/// One step's output samples per type, in the order written; node_main publishes and clears them.
template <class... Ts>
class Outputs {
  static_assert(sizeof...(Ts) == 0 || detail::kDistinct<Ts...>, "node::Outputs: one port per message type");

 public:
  static constexpr std::size_t kSize = sizeof...(Ts);

  template <class T>
  void write(T sample) {
    static_assert(detail::kOneOf<T, Ts...>, "node::Outputs::write: not an output of this adapter");
    std::get<std::vector<T>>(ports_).push_back(std::move(sample));
  }
  template <class T>
  std::vector<T>& get() {
    return std::get<std::vector<T>>(ports_);
  }
  template <class T>
  const std::vector<T>& get() const {
    return std::get<std::vector<T>>(ports_);
  }
  void clear() {
    std::apply([](auto&... v) { (v.clear(), ...); }, ports_);
  }

 private:
  std::tuple<std::vector<Ts>...> ports_;
};

}  // namespace terrlab::node
