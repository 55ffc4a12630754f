#pragma once
// Private to quatviz::core: the length of a 3-vector without spurious underflow or overflow.

#include <cmath>
#include <limits>

namespace qv::detail {

// sqrt(x² + y² + z²), falling back to the scaled std::hypot only when the plain sum of
// squares is subnormal, zero or overflows (the rare case), so that vectors as short as the
// smallest subnormal still get their length, not 0.
template <class T>
inline T vector_norm(T x, T y, T z) noexcept {
  const T s2 = x * x + y * y + z * z;
  if (s2 >= std::numeric_limits<T>::min() && s2 <= std::numeric_limits<T>::max()) return std::sqrt(s2);
  return std::hypot(x, y, z);
}

}  // namespace qv::detail
