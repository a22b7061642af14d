// The DC motor of Section 4.2 built from Table 1 in the test (independent of the
// shipped config): the physical model (35) (x = [theta, omega, i_a]) and the canonical
// form (36) (x = [theta, omega, omega']), both with y = [theta, i_a]. SI units: L_a in H,
// J_m in kg m^2, B_m in N m s/rad.
#pragma once

#include "dob/plant.h"

namespace rgeso::test {

struct MotorParameters {
  double Ra, La, Kb, Kt, Jm, Bm;
};

// Table 1, nominal and (real) columns; mH -> H, g cm^2 -> 1e-7 kg m^2, mNm/(rad/s) -> 1e-3.
inline MotorParameters table1_nominal() { return {0.06, 0.229e-3, 0.0277, 0.0252, 94.7e-7, 0.2108e-3}; }
inline MotorParameters table1_real() { return {0.6, 0.191e-3, 0.0252, 0.0277, 84.9e-7, 0.2318e-3}; }

// (35).
inline dob::Plant motor_physical(const MotorParameters& p) {
  dob::Plant m;
  m.A = dob::Matrix::Zero(3, 3);
  m.A(0, 1) = 1.0;
  m.A(1, 1) = -p.Bm / p.Jm;
  m.A(1, 2) = p.Kt / p.Jm;
  m.A(2, 1) = -p.Kb / p.La;
  m.A(2, 2) = -p.Ra / p.La;
  m.B = dob::Matrix::Zero(3, 1);
  m.B(2, 0) = 1.0 / p.La;
  m.F = m.B.col(0);
  m.C = dob::Matrix::Zero(2, 3);
  m.C(0, 0) = 1.0;
  m.C(1, 2) = 1.0;
  return m;
}

// (36): a_1 = (Ra Bm + Kt Kb) / (La Jm), a_2 = (La Bm + Ra Jm) / (La Jm), b = Kt / (La Jm).
inline dob::Plant motor_canonical(const MotorParameters& p) {
  const double a1 = (p.Ra * p.Bm + p.Kt * p.Kb) / (p.La * p.Jm), a2 = (p.La * p.Bm + p.Ra * p.Jm) / (p.La * p.Jm);
  const double b = p.Kt / (p.La * p.Jm);
  dob::Plant m;
  m.A = dob::Matrix::Zero(3, 3);
  m.A(0, 1) = 1.0;
  m.A(1, 2) = 1.0;
  m.A(2, 1) = -a1;
  m.A(2, 2) = -a2;
  m.B = dob::Matrix::Zero(3, 1);
  m.B(2, 0) = b;
  m.F = m.B.col(0);
  m.C = dob::Matrix::Zero(2, 3);
  m.C(0, 0) = 1.0;
  m.C(1, 1) = p.Bm / p.Kt;
  m.C(1, 2) = p.Jm / p.Kt;
  return m;
}

}  // namespace rgeso::test
