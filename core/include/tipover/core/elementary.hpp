// sin, cos and atan inlined for the evaluation's hot path: the joint angles' rotations (Eqs.
// 2–3) and the force-angle of every axis cost a library call each otherwise, about a third of
// evaluate() on the paper robot. Same accuracy as the C library (within 1 ulp of it, tested in
// test_elementary); arguments outside the range the reductions serve go to the library.
//
// The polynomials and reductions are fdlibm's (FreeBSD msun k_sin.c, k_cos.c, e_rem_pio2.c,
// s_atan.c), under this notice:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunSoft, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace tipover {

struct SineCosine {
  double sin = 0.0;
  double cos = 1.0;
};

namespace elementary_detail {

// The biased binary exponent of x.
inline int exponentOf(double x) {
  return static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff);
}

// sin(x + y) for |x| ≤ π/4, y the tail of the reduced argument (k_sin.c).
inline double sinKernel(double x, double y) {
  constexpr double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03,
                   s3 = -1.98412698298579493134e-04, s4 = 2.75573137070700676789e-06,
                   s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
  const double z = x * x, w = z * z, v = z * x;
  const double r = s2 + z * (s3 + z * s4) + z * w * (s5 + z * s6);
  return x - ((z * (0.5 * y - v * r) - y) - v * s1);
}

// cos(x + y) for |x| ≤ π/4 (k_cos.c).
inline double cosKernel(double x, double y) {
  constexpr double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03,
                   c3 = 2.48015872894767294178e-05, c4 = -2.75573143513906633035e-07,
                   c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
  const double z = x * x, w = z * z;
  const double r = z * (c1 + z * (c2 + z * c3)) + w * w * (c4 + z * (c5 + z * c6));
  const double halfZ = 0.5 * z, v = 1.0 - halfZ;
  return v + (((1.0 - v) - halfZ) + (z * r - x * y));
}

// x − n π/2 as head + tail for |x| < 2^19 (e_rem_pio2.c's medium case: π/2 in three 33-bit
// parts, the later ones only when the earlier cancel); returns n.
inline int reduceByHalfPi(double x, double& head, double& tail) {
  constexpr double twoOverPi = 6.36619772367581382433e-01;
  constexpr double pio2First = 1.57079632673412561417e+00,
                   pio2FirstTail = 6.07710050650619224932e-11;
  constexpr double pio2Second = 6.07710050630396597660e-11,
                   pio2SecondTail = 2.02226624879595063154e-21;
  constexpr double pio2Third = 2.02226624871116645580e-21,
                   pio2ThirdTail = 8.47842766036889956997e-32;
  constexpr double roundingShift = 0x1.8p52;  // adding and removing it rounds to an integer
  const double n = (x * twoOverPi + roundingShift) - roundingShift;
  double r = x - n * pio2First;
  double w = n * pio2FirstTail;
  head = r - w;
  const int exponent = exponentOf(x);
  if (exponent - exponentOf(head) > 16) {
    double t = r;
    w = n * pio2Second;
    r = t - w;
    w = n * pio2SecondTail - ((t - r) - w);
    head = r - w;
    if (exponent - exponentOf(head) > 49) {
      t = r;
      w = n * pio2Third;
      r = t - w;
      w = n * pio2ThirdTail - ((t - r) - w);
      head = r - w;
    }
  }
  tail = (r - head) - w;
  return static_cast<int>(n);
}

}  // namespace elementary_detail

// sin x and cos x.
[[nodiscard]] inline SineCosine sineCosine(double x) {
  using namespace elementary_detail;
  const double magnitude = std::abs(x);
  if (magnitude <= 0.785398163397448279) return {sinKernel(x, 0.0), cosKernel(x, 0.0)};
  if (!(magnitude < 0x1p19)) return {std::sin(x), std::cos(x)};  // huge, infinite or NaN
  double head = 0.0, tail = 0.0;
  const int quadrant = reduceByHalfPi(x, head, tail) & 3;
  const double s = sinKernel(head, tail), c = cosKernel(head, tail);
  switch (quadrant) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

// atan(y / x) for x > 0, i.e. atan2(y, x) in the right half-plane (s_atan.c): y / x reduced
// to one of five intervals around 0, 0.5, 1, 1.5 and ∞, with one division and no rounding of
// y / x itself.
[[nodiscard]] inline double arcTangentOf(double y, double x) {
  constexpr double atanHigh[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                                  9.82793723247329054082e-01, 1.57079632679489655800e+00};
  constexpr double atanLow[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                                 1.39033110312309984516e-17, 6.12323399573676603587e-17};
  constexpr double coefficient[11] = {
      3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
      -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
      6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
      -3.65315727442169155270e-02, 1.62858201153657823623e-02};
  const double magnitude = std::abs(y);
  if (!(magnitude < 0x1p66 * x)) return std::atan2(y, x);  // ±π/2 to rounding, or NaN
  int interval = -1;
  double t = 0.0;
  if (magnitude < 0.4375 * x) {
    t = y / x;
    if (magnitude < 0x1p-27 * x) return t;  // atan t = t to rounding, and −0 stays −0
  } else if (magnitude < 0.6875 * x) {
    interval = 0;
    t = (2.0 * magnitude - x) / (2.0 * x + magnitude);
  } else if (magnitude < 1.1875 * x) {
    interval = 1;
    t = (magnitude - x) / (magnitude + x);
  } else if (magnitude < 2.4375 * x) {
    interval = 2;
    t = (magnitude - 1.5 * x) / (x + 1.5 * magnitude);
  } else {
    interval = 3;
    t = -x / magnitude;
  }
  // s_atan.c's two polynomials in w = t⁴, by Estrin's scheme rather than Horner's: the same
  // terms in a shorter chain of dependent operations.
  const double* a = coefficient;
  const double z = t * t, w = z * z, w2 = w * w, w4 = w2 * w2;
  const double odd = z * ((a[0] + w * a[2]) + w2 * (a[4] + w * a[6]) + w4 * (a[8] + w * a[10]));
  const double even = w * ((a[1] + w * a[3]) + w2 * (a[5] + w * a[7]) + w4 * a[9]);
  if (interval < 0) return t - t * (odd + even);
  const double angle = atanHigh[interval] - ((t * (odd + even) - atanLow[interval]) - t);
  return y < 0.0 ? -angle : angle;
}

// atan x.
[[nodiscard]] inline double arcTangent(double x) { return arcTangentOf(x, 1.0); }

}  // namespace tipover
