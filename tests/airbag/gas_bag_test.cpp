// The control-volume bag against closed forms: mass balance, the unfolding bag, the adiabat of a
// sealed bag under a plate, isentropic blow-down through a choked vent, Newtonian wall cooling,
// and the first law with every flow at once.
#include "sim/airbag/gas_bag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "sim/airbag/bag_geometry.h"
#include "sim/airbag/orifice_flow.h"

namespace sim::airbag {
namespace {

const BagShape kBag{Eigen::Vector3d::Constant(0.25)};

GasBagParams params() {
  GasBagParams p;
  p.inflator.mass_flow = Table1D({0.0, 0.005, 0.025, 0.03}, {0.0, 2.5, 2.5, 0.0}, Table1D::Outside::Zero);
  p.inflator.temperature = Table1D({0.0, 0.03}, {600.0, 600.0});
  p.full_volume = kBag.volume();
  p.surface_area = kBag.surface_area();
  return p;
}

// A taut bag of volume V at p0, T0, not deployed.
GasBagState taut(const GasBagParams& p, double V, double p0, double T0) {
  GasBagState s;
  s.gas = {p0 * V / (p.gas.R * T0), p0 * V / (p.gas.k - 1.0), V};
  return s;
}

// Runs steps of dt to t_end with the free volume V_free(t), calling each(s, t) after every commit.
void run(const GasBagParams& p, GasBagState& s, double dt, double t_end, const std::function<double(double)>& V_free,
         const std::function<void(const GasBagState&, double)>& each = {}) {
  const long n = std::lround(t_end / dt);
  for (long i = 1; i <= n; ++i) {
    const double t = i * dt;
    commit(p, s, t, dt, V_free(t));
    if (each) each(s, t);
  }
}

// D-1: what the bag holds is what came in less what went out.
TEST(GasBag, MassBalance) {
  GasBagParams p = params();
  p.vents.push_back({"vent", 2e-3, 0.65, 0.0});
  p.permeability = 2e-7;
  GasBagState s;
  deploy(s, 0.0);
  double worst = 0.0;
  run(p, s, 1e-4, 0.08, [&](double) { return p.full_volume; },
      [&](const GasBagState& st, double) { worst = std::max(worst, std::abs(st.gas.mass - (st.mass_in - st.mass_out))); });
  EXPECT_LT(worst, 1e-6 * s.mass_in);
  EXPECT_GT(s.mass_out, 0.2 * s.mass_in);  // the vent did carry gas out
  EXPECT_NEAR(s.mass_in / p.inflator.mass_flow.integral(0.0, 0.03), 1.0, 1e-9);
}

// Unfolding: at the ambient pressure, the gas at the inflator's temperature fills m R T_in / p.
TEST(GasBag, UnfoldingBagStaysAtAmbientPressureUntilFull) {
  GasBagParams p = params();
  GasBagState s;
  deploy(s, 0.0);
  int slack = 0, taut_steps = 0;
  run(p, s, 1e-4, 0.03, [&](double) { return p.full_volume; }, [&](const GasBagState& st, double) {
    if (st.gas.volume < p.full_volume) {
      ++slack;
      EXPECT_DOUBLE_EQ(pressure(p.gas, st.gas), p.gas.p_ambient);
      EXPECT_NEAR(st.gas.volume / (st.gas.mass * p.gas.R * 600.0 / p.gas.p_ambient), 1.0, 1e-12);
    } else {
      ++taut_steps;
      EXPECT_GT(pressure(p.gas, st.gas), p.gas.p_ambient);
    }
  });
  EXPECT_GT(slack, 10);
  EXPECT_GT(taut_steps, 10);
}

// Filling through the instant the bag becomes taut: the enthalpy that came in is the gas's
// internal energy plus the work of pushing the atmosphere aside, H_in = U + p_a V, at every step
// (a substep across the switch would otherwise put part of its energy on the wrong side).
TEST(GasBag, EnergyIsConservedAcrossTheInstantTheBagBecomesTaut) {
  const GasBagParams p = params();
  GasBagState s;
  deploy(s, 0.0);
  bool crossed = false;
  run(p, s, 1e-4, 0.03, [&](double) { return p.full_volume; }, [&](const GasBagState& st, double) {
    crossed = crossed || st.gas.volume >= p.full_volume;
    ASSERT_NEAR(st.enthalpy_in, st.gas.energy + p.gas.p_ambient * st.gas.volume, 1e-12 * st.enthalpy_in);
  });
  EXPECT_TRUE(crossed);
}

// Simpson's rule of the plate's work on the gas over one step, δ linear in t, the pressure on
// the committed state's adiabat (what the stages of the integrator see).
double plate_work(const GasBagParams& p, const GasBagState& s, double d0, double d1) {
  auto f = [&](double d) { return (pressure_at(p, s, p.full_volume - kBag.cap_volume(d, 0.25)) - p.gas.p_ambient) * kBag.cap_area(d, 0.25); };
  double w = 0.0;
  const int n = 64;
  for (int i = 0; i < n; ++i) {
    const double a = d0 + (d1 - d0) * i / n, b = d0 + (d1 - d0) * (i + 1) / n;
    w += (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b));
  }
  return w;
}

// A sealed rigid bag flattened by a plate: p V^k = const, and the plate's work is the gas's
// internal energy gained plus the atmosphere's share.
TEST(GasBag, SealedBagUnderAPlateFollowsTheAdiabat) {
  const GasBagParams p = params();
  GasBagState s = taut(p, p.full_volume, 150e3, 300.0);
  const double K = pressure(p.gas, s.gas) * std::pow(s.gas.volume, p.gas.k), U0 = s.gas.energy, V0 = s.gas.volume;
  const double speed = 5.0, dt = 1e-4;  // δ = 5 m/s · t to 0.15 m
  auto delta = [&](double t) { return speed * t; };
  double work = 0.0;
  for (int i = 1; i <= 300; ++i) {
    work += plate_work(p, s, delta((i - 1) * dt), delta(i * dt));
    commit(p, s, i * dt, dt, p.full_volume - kBag.cap_volume(delta(i * dt), 0.25));
    EXPECT_NEAR(pressure(p.gas, s.gas) * std::pow(s.gas.volume, p.gas.k) / K, 1.0, 1e-12);
  }
  EXPECT_NEAR(s.gas.volume, p.full_volume - kBag.cap_volume(0.15, 0.25), 1e-15);
  EXPECT_NEAR(pressure(p.gas, s.gas) / (150e3 * std::pow(V0 / s.gas.volume, p.gas.k)), 1.0, 1e-12);
  EXPECT_NEAR(work / ((s.gas.energy - U0) + p.gas.p_ambient * (s.gas.volume - V0)), 1.0, 1e-10);
}

// Choked blow-down of a rigid bag: p/p0 = [1 + (k−1)/2 · C_d A Γ c0/V · t]^(−2k/(k−1)),
// Γ = (2/(k+1))^((k+1)/(2(k−1))), while p_ambient/p < 0.528.
TEST(GasBag, ChokedBlowDownMatchesTheIsentropicClosedForm) {
  GasBagParams p = params();
  p.inflator.mass_flow = Table1D({0.0, 1.0}, {0.0, 0.0}, Table1D::Outside::Zero);
  p.vents.push_back({"vent", 1e-4, 0.7, 0.0});
  const double V = 0.05, p0 = 500e3, T0 = 300.0, k = p.gas.k;
  GasBagState s = taut(p, V, p0, T0);
  deploy(s, 0.0);
  const double Gamma = std::pow(2.0 / (k + 1.0), (k + 1.0) / (2.0 * (k - 1.0))), c0 = std::sqrt(k * p.gas.R * T0);
  const double a = 0.5 * (k - 1.0) * 0.7 * 1e-4 * Gamma * c0 / V;
  int checked = 0;
  run(p, s, 1e-4, 0.2, [&](double) { return V; }, [&](const GasBagState& st, double t) {
    const double exact = p0 * std::pow(1.0 + a * t, -2.0 * k / (k - 1.0));
    if (p.gas.p_ambient / exact >= critical_pressure_ratio(k)) return;
    EXPECT_NEAR(pressure(p.gas, st.gas) / exact, 1.0, 1e-8) << t;
    // The isentrope: T/T0 = (p/p0)^((k−1)/k).
    EXPECT_NEAR(temperature(p.gas, st.gas) / (T0 * std::pow(exact / p0, (k - 1.0) / k)), 1.0, 1e-8);
    ++checked;
  });
  EXPECT_GT(checked, 100);
}

// Newtonian cooling of a sealed rigid bag: T − T_a = (T0 − T_a) exp(−h A t / (m c_v)).
TEST(GasBag, HeatLossCoolsTheGasExponentially) {
  GasBagParams p = params();
  p.inflator.mass_flow = Table1D({0.0, 1.0}, {0.0, 0.0}, Table1D::Outside::Zero);
  p.heat_transfer = 40.0;
  GasBagState s = taut(p, p.full_volume, 200e3, 700.0);
  deploy(s, 0.0);
  const double m = s.gas.mass, Ta = p.gas.T_ambient;
  run(p, s, 1e-4, 0.1, [&](double) { return p.full_volume; });
  const double exact = Ta + (700.0 - Ta) * std::exp(-40.0 * p.surface_area * 0.1 / (m * p.gas.cv()));
  EXPECT_NEAR(temperature(p.gas, s.gas) / exact, 1.0, 1e-10);
  EXPECT_NEAR(s.heat_lost, m * p.gas.cv() * (700.0 - exact), 1e-8 * s.heat_lost);
}

// The first law with inflow, vents, porosity, heat loss and a plate at once: the plate's work on
// the gas = ΔU − H_in + H_out + Q + p_ambient ΔV (to the quadrature of the plate's work).
TEST(GasBag, EnergyBalanceWithEveryFlow) {
  GasBagParams p = params();
  p.vents.push_back({"vent", 1.5e-3, 0.65, 0.0});
  p.permeability = 1e-7;
  p.heat_transfer = 30.0;
  GasBagState s = taut(p, p.full_volume, 130e3, 320.0);
  deploy(s, 0.0);
  const double U0 = s.gas.energy, V0 = s.gas.volume, dt = 1e-4;
  auto delta = [](double t) { return 0.12 * std::sin(20.0 * t); };  // in and out again
  double work = 0.0;
  for (int i = 1; i <= 600; ++i) {
    work += plate_work(p, s, delta((i - 1) * dt), delta(i * dt));
    commit(p, s, i * dt, dt, p.full_volume - kBag.cap_volume(delta(i * dt), 0.25));
    ASSERT_GE(s.gas.volume, p.full_volume - kBag.cap_volume(delta(i * dt), 0.25) - 1e-15);  // stays taut
  }
  const double balance = (s.gas.energy - U0) - s.enthalpy_in + s.enthalpy_out + s.heat_lost +
                         p.gas.p_ambient * (s.gas.volume - V0);
  EXPECT_GT(std::abs(work), 100.0);
  EXPECT_NEAR(work, balance, 1e-9 * (std::abs(work) + s.enthalpy_in));
}

TEST(GasBag, RejectsABagWithoutVolumeOrAVentLargerThanTheBag) {
  GasBagParams p = params();
  p.full_volume = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = params();
  p.vents.push_back({"vent", p.surface_area * 1.01, 0.6, 0.0});
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vents"), std::string::npos);
  }
  p = params();
  p.inflator.mass_flow = Table1D({0.0, 1.0}, {0.0, 0.0}, Table1D::Outside::Zero);
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_NO_THROW(params().validate());
}

}  // namespace
}  // namespace sim::airbag
