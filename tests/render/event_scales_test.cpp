// Tests render/event_scales.cpp, render/palette.cpp and the beams of render/scene_builder.cpp:
// scales span the whole event, legends use the deck's units, the colour map runs blue to red,
// region colours are fixed, beams are coloured by stress / Fty where the deck gives it, and a
// broken beam is drawn broken.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "render/event_scales.h"
#include "render/scene_builder.h"
#include "render/palette.h"
#include "synthetic_scene.h"

namespace {

TEST(EventScales, MaximaOverTheWholeEventInDeckUnits) {
  sim::Recording rec = render_test::seated_recording(5);
  const auto si = render::event_scales(rec, render::BeamColouring::Stress);
  EXPECT_DOUBLE_EQ(si.belt_force.max_si, 9000.0);  // lap belt at t = 0.2 s
  EXPECT_DOUBLE_EQ(si.beam.max_si, 320e6);          // front legs at t = 0.2 s
  EXPECT_EQ(si.belt_force.unit, "kN");
  EXPECT_EQ(si.beam.unit, "MPa");
  EXPECT_NEAR(si.belt_force.max_si / si.belt_force.display_factor, 9.0, 1e-12);
  EXPECT_NEAR(si.max_contact_force, std::hypot(1500.0, 10000.0), 1e-9);

  rec.scene.deck_units = sim::UnitSystem::English;
  const auto en = render::event_scales(rec, render::BeamColouring::Stress);
  EXPECT_EQ(en.belt_force.unit, "lbf");
  EXPECT_NEAR(en.belt_force.max_si / en.belt_force.display_factor, 9000.0 / 4.4482216152605, 1e-9);
  EXPECT_EQ(en.beam.unit, "ksi");
  EXPECT_NEAR(en.beam.max_si / en.beam.display_factor, 320e6 / 6.894757293168361e6, 1e-6);  // 1 ksi = 6.894757 MPa

  const auto strain = render::event_scales(rec, render::BeamColouring::PlasticStrain);
  EXPECT_EQ(strain.beam.unit, "%");
  EXPECT_NEAR(strain.beam.max_si, (320e6 - 250e6) / 250e6 * 0.05, 1e-12);
}

TEST(EventScales, UnloadedEventsGetAUnitScale) {
  sim::Recording rec = render_test::seated_recording(1);  // t = 0: no belt force, no stress
  const auto s = render::event_scales(rec, render::BeamColouring::Stress);
  EXPECT_GT(s.belt_force.max_si, 0.0);
  EXPECT_GT(s.beam.max_si, 0.0);
}

TEST(Palette, ColourMapRunsBlueToRedAndClamps) {
  const render::Rgba lo = render::colour_map(0.0), hi = render::colour_map(1.0);
  EXPECT_GT(lo.b, lo.r);
  EXPECT_GT(hi.r, hi.b);
  EXPECT_EQ(render::colour_map(-3.0), lo);
  EXPECT_EQ(render::colour_map(7.0), hi);
  EXPECT_EQ(render::colour_map(std::nan("")), lo);
}

TEST(Palette, EveryRegionHasItsOwnColour) {
  for (int a = 0; a <= static_cast<int>(sim::BodyRegion::Other); ++a)
    for (int b = a + 1; b <= static_cast<int>(sim::BodyRegion::Other); ++b)
      EXPECT_NE(render::region_colour(static_cast<sim::BodyRegion>(a)), render::region_colour(static_cast<sim::BodyRegion>(b)));
}

}  // namespace

namespace {

// One straight beam along W x from 0 to 1 m, with its stress and allowable.
sim::Recording one_beam(double stress, double yield_allowable, int broken_end = -1) {
  sim::Recording rec;
  sim::Snapshot snap;
  sim::SnapBeam b;
  b.element = 7;
  for (int k = 0; k <= 8; ++k) b.centerline_W.emplace_back(k / 8.0, 0.0, 0.0);
  b.radius = 0.01;
  b.stress = stress;
  b.yield_allowable = yield_allowable;
  b.broken_end = broken_end;
  snap.beams.push_back(b);
  rec.snapshots.push_back(snap);
  return rec;
}

TEST(EventScales, AutoColoursByStressOverYieldWhereTheDeckGivesFty) {
  const sim::Recording rated = one_beam(300e6, 250e6), unrated = one_beam(300e6, 0.0);
  EXPECT_EQ(render::resolve_colouring(rated, render::BeamColouring::Auto), render::BeamColouring::StressRatio);
  EXPECT_EQ(render::resolve_colouring(unrated, render::BeamColouring::Auto), render::BeamColouring::Stress);
  EXPECT_EQ(render::resolve_colouring(rated, render::BeamColouring::PlasticStrain), render::BeamColouring::PlasticStrain);
  const render::EventScales s = render::event_scales(rated, render::BeamColouring::Auto);
  EXPECT_DOUBLE_EQ(s.beam.max_si, 1.0);  // fixed: the top colour is yield, whatever the event reached
  const sim::SnapBeam& b = rated.snapshots[0].beams[0];
  EXPECT_DOUBLE_EQ(render::beam_colour_value(b, render::BeamColouring::StressRatio).value(), 1.2);
  EXPECT_FALSE(render::beam_colour_value(unrated.snapshots[0].beams[0], render::BeamColouring::StressRatio).has_value());
}

// The tube's vertices along x (m): a broken beam leaves a gap at its broken end.
std::vector<double> beam_vertex_x(const sim::Recording& rec) {
  const render::EventScales scales = render::event_scales(rec, render::BeamColouring::Auto);
  const render::DrawList list = render::build_draw_list(rec.snapshots[0], rec.scene, scales, {}, nullptr);
  std::vector<double> x;
  for (const render::Vertex& v : list.solid.vertices) x.push_back(v.p[0]);
  return x;
}

TEST(SceneBuilder, ABrokenBeamIsDrawnWithAGapAtItsBrokenEndInTheRuptureColour) {
  auto in_gap = [](double x) { return x > 0.7 + 0.011 && x < 0.88 - 0.011; };
  const std::vector<double> intact = beam_vertex_x(one_beam(300e6, 250e6));
  EXPECT_TRUE(std::any_of(intact.begin(), intact.end(), in_gap));
  const std::vector<double> broken = beam_vertex_x(one_beam(300e6, 250e6, 1));
  EXPECT_FALSE(broken.empty());
  EXPECT_FALSE(std::any_of(broken.begin(), broken.end(), in_gap));
  const std::vector<double> broken_i = beam_vertex_x(one_beam(300e6, 250e6, 0));
  EXPECT_FALSE(std::any_of(broken_i.begin(), broken_i.end(), [](double x) { return x > 0.131 && x < 0.289; }));
  const sim::Recording r = one_beam(300e6, 250e6, 1);
  const render::DrawList list = render::build_draw_list(r.snapshots[0], r.scene, render::event_scales(r, render::BeamColouring::Auto), {}, nullptr);
  for (const render::Vertex& v : list.solid.vertices) {
    EXPECT_EQ(v.rgba[0], render::kRuptureColour.r);
    EXPECT_EQ(v.rgba[2], render::kRuptureColour.b);
  }
}

}  // namespace
