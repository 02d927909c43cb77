#pragma once
// The overload set idiom for std::visit: Overloaded{[](const A&) {...}, [](const B&) {...}}.

namespace coons {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace coons
