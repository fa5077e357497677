// A value set for a scope and put back when the scope ends, by return or by exception: for
// settings of an object shared by several callers (a halo plan's inflow states, its smooth
// range), which a caller changes for one fill only.
#pragma once
#include <utility>

namespace pbxshock {

template <class T>
class ScopedAssignment {
 public:
  ScopedAssignment(T& target, T value) : target_(target), saved_(target) { target_ = std::move(value); }
  ~ScopedAssignment() { target_ = std::move(saved_); }
  ScopedAssignment(const ScopedAssignment&) = delete;
  ScopedAssignment& operator=(const ScopedAssignment&) = delete;

 private:
  T& target_;
  T saved_;
};

}  // namespace pbxshock
