#pragma once
// Four pseudo-2-D contacts (or spheres) side by side, for the bond loop, the Coulomb-only pairs and
// the Verlet passes. One bond's law is a chain of dependent operations (a square root, a division,
// the caps) and one bond after another leaves the CPU waiting on it; four bonds in the lanes of
// one register run it at the cost of one. The contact law
// is written once (contact_law.hpp) over a "kind" of values: OneContact<D> (double, Eigen vectors)
// or BondLanes (these types). Each lane does exactly the arithmetic of the one-contact law, in the
// same order (the engine is compiled without floating-point contraction), so its results are the
// same bit for bit.
#include "benderlab/dem/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>

namespace benderlab::dem {

constexpr int lane_count = 4;

// Loops over lanes get a second copy compiled for AVX2, taken where the CPU has it: the four lanes
// then fill one register (baseline x86-64 has SSE2 and takes two). AVX2 brings no fused
// multiply-add, so the arithmetic is unchanged. Not in sanitizer builds: there gcc 12's UBSan
// reports a null `this` in the lanes' member functions (LaneVec2::squaredNorm) inlined into the
// AVX2 copy of the bond loop, and not in the baseline copy of the same code, which the sanitizers
// then check; whether the report is gcc's or ours is not settled.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define BENDERLAB_LANES_AVX2 [[gnu::target("avx2")]]
inline bool cpu_has_avx2() { return __builtin_cpu_supports("avx2"); }
#endif

// GCC/Clang vector extensions: arithmetic, comparisons and ?: work lane by lane, and a double
// operand is broadcast to all lanes.
typedef double Lanes __attribute__((vector_size(8 * lane_count)));
using LaneMask = decltype(Lanes{} < Lanes{});

// A vector in the x-z plane per lane (x and z are Vec<2>'s components 0 and 1).
struct LaneVec2 {
  Lanes x;
  Lanes z;

  Lanes dot(const LaneVec2& o) const { return x * o.x + z * o.z; }
  Lanes squaredNorm() const { return x * x + z * z; }
  LaneVec2& operator+=(const LaneVec2& o) {
    x += o.x;
    z += o.z;
    return *this;
  }
  LaneVec2& operator-=(const LaneVec2& o) {
    x -= o.x;
    z -= o.z;
    return *this;
  }
  LaneVec2& operator*=(const Lanes& s) {
    x *= s;
    z *= s;
    return *this;
  }
};

inline LaneVec2 operator+(const LaneVec2& a, const LaneVec2& b) { return {a.x + b.x, a.z + b.z}; }
inline LaneVec2 operator-(const LaneVec2& a, const LaneVec2& b) { return {a.x - b.x, a.z - b.z}; }
inline LaneVec2 operator-(const LaneVec2& a) { return {-a.x, -a.z}; }
inline LaneVec2 operator*(const Lanes& s, const LaneVec2& a) { return {s * a.x, s * a.z}; }
inline LaneVec2 operator*(const LaneVec2& a, const Lanes& s) { return {a.x * s, a.z * s}; }
inline LaneVec2 operator*(double s, const LaneVec2& a) { return {s * a.x, s * a.z}; }
inline LaneVec2 operator*(const LaneVec2& a, double s) { return {a.x * s, a.z * s}; }
inline LaneVec2 operator/(const LaneVec2& a, double s) { return {a.x / s, a.z / s}; }

// The pseudo-2-D cross products of geometry.hpp, lane by lane.
inline LaneVec2 cross(const Lanes& omega_y, const LaneVec2& r) { return {omega_y * r.z, -omega_y * r.x}; }
inline Lanes torque_of(const LaneVec2& r, const LaneVec2& f) { return r.z * f.x - r.x * f.z; }

// The operations the law needs beyond arithmetic, for both kinds: a mask's "any lane", a choice
// by mask, a square root, a clamp and max(x, 0) (std::max's rule: x unless x < 0, so -0 and NaN
// pass).
inline bool any(bool m) { return m; }
inline bool any(const LaneMask& m) {
  bool set = false;
  for (int k = 0; k < lane_count; ++k) set = set || m[k] != 0;
  return set;
}
template <typename T> T choose(bool m, const T& a, const T& b) { return m ? a : b; }
inline Lanes choose(const LaneMask& m, const Lanes& a, const Lanes& b) { return m ? a : b; }
inline LaneVec2 choose(const LaneMask& m, const LaneVec2& a, const LaneVec2& b) {
  return {m ? a.x : b.x, m ? a.z : b.z};
}
template <typename R> R filled(double v) {
  if constexpr (std::is_same_v<R, double>) {
    return v;
  } else {
    return R{} + v;
  }
}
inline double square_root(double v) { return std::sqrt(v); }
inline Lanes square_root(const Lanes& v) {
  Lanes r;
  for (int k = 0; k < lane_count; ++k) r[k] = std::sqrt(v[k]);
  return r;
}
// std::clamp's rule: low if v < low, else high if high < v, else v.
inline double clamped(double v, double low, double high) { return std::clamp(v, low, high); }
inline Lanes clamped(const Lanes& v, double low, double high) {
  return v < low ? filled<Lanes>(low) : (high < v ? filled<Lanes>(high) : v);
}
inline double at_least_zero(double v) { return v < 0.0 ? 0.0 : v; }
inline Lanes at_least_zero(const Lanes& v) { return v < 0.0 ? Lanes{} : v; }

// The lanes moved up by one, `first` entering lane 0 (the last lane leaves).
inline Lanes shift_in(double first, const Lanes& v) {
  static_assert(lane_count == 4, "shift_in names the lanes one by one");
  return __builtin_shufflevector(Lanes{first}, v, 0, 4, 5, 6);
}

// Lanes from consecutive entries [first, first + lane_count) of a per-sphere or per-bond array.
inline Lanes load_lanes(const double* a, std::size_t first) {
  Lanes r;
  std::memcpy(&r, a + first, sizeof(Lanes));
  return r;
}
// Vec<2> arrays hold x, z, x, z, ...: two plain loads and a shuffle, not eight single ones.
inline LaneVec2 load_lanes(const Vec<2>* a, std::size_t first) {
  static_assert(lane_count == 4 && sizeof(Vec<2>) == 2 * sizeof(double), "two loads of x, z pairs");
  Lanes low;
  Lanes high;
  std::memcpy(&low, a[first].data(), sizeof(Lanes));
  std::memcpy(&high, a[first + 2].data(), sizeof(Lanes));
  return {__builtin_shufflevector(low, high, 0, 2, 4, 6), __builtin_shufflevector(low, high, 1, 3, 5, 7)};
}
inline void store_lanes(const LaneVec2& v, Vec<2>* a, std::size_t first) {
  const Lanes low = __builtin_shufflevector(v.x, v.z, 0, 4, 1, 5);
  const Lanes high = __builtin_shufflevector(v.x, v.z, 2, 6, 3, 7);
  std::memcpy(a[first].data(), &low, sizeof(Lanes));
  std::memcpy(a[first + 2].data(), &high, sizeof(Lanes));
}
inline void store_lanes(const Lanes& v, double* a, std::size_t first) { std::memcpy(a + first, &v, sizeof(Lanes)); }

} // namespace benderlab::dem
