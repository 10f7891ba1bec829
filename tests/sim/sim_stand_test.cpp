// The robot held by a stiff joint PD in its stand pose (sim::run_pd_stand, no controller): on flat ground it stands
// 20 s with foot motion < 0.5 mm; in a 50° groove with μ = 1 it stands without slipping (< 1 mm); on a single 50°
// plane with μ = 1 it must slide (no static contact force within 45° of a normal 50° from vertical can carry a
// weight) — the test that the contact model can say no.
#define BOOST_TEST_MODULE sim_stand
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <steepwalk/sim/stand.hpp>

#include <cstdio>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;

namespace {

sim::StandResult stand(sim::StandConfig::TerrainKind kind, double angle_deg, double mu, double seconds,
                       int substeps = sim::StandConfig{}.substeps) {
  const model::HyqModel m;
  sim::StandConfig c;
  c.substeps = substeps;
  c.terrain = kind;
  c.angle_deg = angle_deg;
  c.mu = mu;
  c.duration_s = seconds;
  const sim::StandResult r = sim::run_pd_stand(m, c);
  std::printf("stand terrain=%d angle=%.0f mu=%.2f substeps=%d: %s\n", static_cast<int>(kind), angle_deg, mu,
              substeps, sim::to_json(r).c_str());
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(flat_ground_stand_holds_20_s) {
  const auto r = stand(sim::StandConfig::TerrainKind::kFlat, 0.0, 1.0, 20.0);
  BOOST_TEST(r.max_foot_slip_m < 0.5e-3);
  BOOST_TEST(r.all_feet_in_contact);
  BOOST_TEST(std::abs(r.base_drop_m) < 0.02);
  BOOST_TEST(r.sim_time_s == 20.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(groove_50_deg_mu_1_stand_holds) {
  const auto r = stand(sim::StandConfig::TerrainKind::kGroove, 50.0, 1.0, 20.0);
  BOOST_TEST(r.max_foot_slip_m < 1e-3);
  BOOST_TEST(r.all_feet_in_contact);
  BOOST_TEST(std::abs(r.base_drop_m) < 0.02);
}

BOOST_AUTO_TEST_CASE(single_50_deg_plane_mu_1_slides) {
  const auto r = stand(sim::StandConfig::TerrainKind::kSlope, 50.0, 1.0, 2.0);
  BOOST_TEST(r.max_foot_slip_m > 0.05);
}

// The default is one 1 ms step per period; the groove stand holds the same with 2 and 4 substeps.
BOOST_AUTO_TEST_CASE(groove_stand_holds_at_2_and_4_substeps) {
  for (int n : {2, 4}) {
    const auto r = stand(sim::StandConfig::TerrainKind::kGroove, 50.0, 1.0, 10.0, n);
    BOOST_TEST(r.max_foot_slip_m < 1e-3);
    BOOST_TEST(r.all_feet_in_contact);
  }
}
