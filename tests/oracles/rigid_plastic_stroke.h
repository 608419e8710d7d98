#pragma once
// Closed form (an oracle for tests/samples/dynamic_seat_test.cpp and the seat-only checks of
// docs/validation.md, tools/validation): the stroke at t = T of a rigid–plastic absorber carrying
// a mass under a symmetric triangular floor pulse of peak A (m/s²) at t_p = T/2, T in s. a_c
// (m/s²) is the absorber's own acceleration F/m − g_s (g_s: gravity along the stroke). The floor
// drives the mass through the tube: stroking starts at t₁ = t_p·a_c/A, when a(t) reaches a_c, and
// then s̈ = a(t) − a_c, s(t₁) = ṡ(t₁) = 0, so
//   s(T) = ∫_{t₁}^{T} (T − τ)·(a(τ) − a_c) dτ
//        = A/t_p·[T·(t_p² − t₁²)/2 − (t_p³ − t₁³)/3] − a_c·[T·(t_p − t₁) − (t_p² − t₁²)/2]
//          + A·(T − t_p)²/3 − a_c·(T − t_p)²/2
// valid while ṡ stays positive up to T (it still strokes) and a_c < A. Result in m.
namespace oracles {

inline double triangle_pulse_stroke(double A, double T, double a_c) {
  const double tp = 0.5 * T, t1 = tp * a_c / A;
  return A / tp * (T * (tp * tp - t1 * t1) / 2 - (tp * tp * tp - t1 * t1 * t1) / 3) -
         a_c * (T * (tp - t1) - (tp * tp - t1 * t1) / 2) + A * (T - tp) * (T - tp) / 3 - a_c * (T - tp) * (T - tp) / 2;
}

}  // namespace oracles
