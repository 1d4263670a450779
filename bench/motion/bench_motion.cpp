// (6+)DOF performance (issue 4 "Performance").
//
//   BM_MultibodyStep/prescribed, /free   one store with four hinged fins, one RK4 step of 1 ms per
//                                        iteration, table aerodynamics and gravity at every stage;
//                                        counter steps_per_s
//   BM_Trajectory135s/telemetry_every:N  the examples/mk84-ballistic folding-fin store flown for 135 s at
//                                        1 ms (135,000 steps) through run_trajectory: deck already
//                                        parsed, telemetry written every N steps (1: every step;
//                                        1000000000: only the first and last rows)
//
// The trajectory keeps the example's store, tables, ejectors and fin deployment but uses the constant
// atmosphere and no ground stop, so that it flies the whole 135 s (a drop from 20,000 ft lands after 36 s).

#include <benchmark/benchmark.h>

#include <filesystem>

#include "case/case.hpp"
#include "coupling/trajectory_run.hpp"
#include "motion/aero_model.hpp"
#include "motion/atmosphere.hpp"
#include "motion/multibody.hpp"

using namespace freeflight;
namespace fs = std::filesystem;

namespace {

const coupling::TrajectoryConfig& example_config() {
  static const deck::Case c =
      deck::load_case(fs::path(FREEFLIGHT_SOURCE_DIR) / "examples/mk84-ballistic/mk84-folding-fins.toml");
  return *c.trajectory;
}

void BM_MultibodyStep(benchmark::State& state) {
  const bool free_fins = state.range(0) == 1;
  coupling::TrajectoryBody body = example_config().bodies.front();
  for (motion::HingedComponent& c : body.body.components) {
    if (free_fins) {
      c.mode = motion::HingeMode::free;
      c.free.spring_stiffness = 50.0;
      c.free.spring_rest_angle = 0.0;
      c.free.damping = 0.5;
    } else {
      c.cycles = {{0.0, 1.0, 1e6, 1e6 + 1.0, 0.01}};  // moving all the time: no step ends at rest
    }
  }
  motion::GravityField gravity{motion::Gravity{}, 6096.0, 0.0};
  motion::MultibodyIntegrator integ(body.body, gravity);
  const motion::AtmosphereState air = motion::us1976(6096.0);
  const Vec3 air_velocity = coupling::free_stream_velocity(0.8 * air.speed_of_sound, 0.0, 0.0);

  motion::RigidBodyState main;
  main.attitude = body.attitude;
  main.position = rotate(main.attitude, body.body.cg);
  main.omega = {0.3, 0.1, -0.2};
  const motion::MultibodyState start = motion::initial_state(body.body, main, 0.0);
  motion::MultibodyState s = start;
  const auto loads = [&](double, const motion::MultibodyState& st, motion::ExternalLoads& out) {
    motion::AeroInput in;
    in.attitude = st.main.attitude;
    in.cg_velocity_inertial = st.main.velocity;
    in.omega_body = st.main.omega;
    in.cg_body = body.body.cg;
    in.air_velocity_inertial = air_velocity;
    in.air = air;
    const motion::AeroLoads a = motion::aero_loads(body.aero_table, body.aero_reference, in);
    out.main = {a.force_inertial, a.moment_inertial};
  };
  const double dt = 1e-3;
  long k = 0;
  for (auto _ : state) {
    integ.step(s, static_cast<double>(k) * dt, dt, loads);
    benchmark::DoNotOptimize(s.main.omega);
    // Start over every 100 s of flight, far from any terminal state (a copy, amortised to nothing).
    if (++k == 100000) {
      k = 0;
      s = start;
    }
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MultibodyStep)->ArgName("free_fins")->Arg(0)->Arg(1);

void BM_Trajectory135s(benchmark::State& state) {
  coupling::TrajectoryConfig cfg = example_config();
  cfg.end_time = 135.0;
  cfg.dt = 1e-3;
  cfg.stop_at_ground = false;
  cfg.atmosphere.model = motion::AtmosphereModel::constant;
  cfg.telemetry_every = state.range(0);
  cfg.checkpoint_every = 0;
  const fs::path dir = fs::temp_directory_path() / "ff_bench_trajectory";
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir);
    fs::create_directories(dir);
    coupling::RunContext ctx;
    ctx.output_dir = dir;
    state.ResumeTiming();
    steps = coupling::run_trajectory(cfg, ctx).steps;
  }
  fs::remove_all(dir);
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["steps_per_s"] = benchmark::Counter(
      static_cast<double>(steps) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Trajectory135s)
    ->ArgName("telemetry_every")
    ->Arg(1)
    ->Arg(1000000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
