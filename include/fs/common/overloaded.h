#pragma once
/// @file
/// One visitor from several lambdas: `std::visit(Overloaded{[](const A&) {...}, [](const B&) {...}}, v)`.

namespace fs {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace fs
