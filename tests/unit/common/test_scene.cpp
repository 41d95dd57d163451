// The checked scene reader: typed access, unknown keys, list items, overrides, load errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/scene.hpp"

namespace urosim {
namespace {

namespace fs = std::filesystem;

// Writes `text` to a file named after the running test, so parallel test runs never collide.
fs::path write_scene(const std::string& text, const std::string& suffix = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "urosim_scene_tests";
  fs::create_directories(dir);
  const fs::path file = dir / (std::string(info->name()) + suffix + ".yaml");
  std::ofstream(file) << text;
  return file;
}

Scene load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return Scene::load(write_scene(text), overrides);
}

// Runs `f` and returns the InputError message, or "" when nothing is thrown.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

const char* const kScene = R"(
scene: healthy_ureter
time: {end: 1.0 s, fluid_dt: 1e-4 s, solid_dt: auto}
output: {dir: out/healthy, probes: [{name: mid, at: [0, 0, 10.5 cm]}]}
fluid:
  density: 1 g/cm3
  viscosity: 0.01 P
solid:
  threads: 2
  mesh: {generate: ureter, around: 10}
  material: {young: 5 kPa, poisson: 0.35}
  effects:
    - fixed_nodes: {sets: [end_proximal, end_distal]}
    - intra_abdominal_pressure: {pressure: 4000 Ba}
    - contact: {}
    - contact:
coupling: {scheme: implicit, substeps: 10, verbose: yes}
diagnostics: [reflux, bolus_velocity]
)";

TEST(Scene, ReadsTypedValues) {
  const Scene scene = load(kScene);
  EXPECT_EQ(scene.name(), "healthy_ureter");
  const Node root = scene.root();
  const Node time = root.child("time");
  EXPECT_EQ(time.path(), "time");
  EXPECT_DOUBLE_EQ(time.quantity("end", Dim::time), 1.0);
  EXPECT_DOUBLE_EQ(time.quantity("fluid_dt", Dim::time), 1e-4);
  EXPECT_DOUBLE_EQ(time.quantity("missing", Dim::time, 2.5), 2.5);
  EXPECT_EQ(time.quantity_or_word("solid_dt", Dim::time, "auto", 1e-3), std::nullopt);
  EXPECT_EQ(time.quantity_or_word("absent", Dim::time, "auto", 1e-3), 1e-3);
  EXPECT_EQ(time.quantity_or_word("end", Dim::time, "auto", std::nullopt), 1.0);
  time.done();

  const Node fluid = root.child("fluid");
  EXPECT_DOUBLE_EQ(fluid.quantity("density", Dim::density), 1.0);
  EXPECT_DOUBLE_EQ(fluid.quantity("viscosity", Dim::viscosity), 0.01);
  fluid.done();

  const Node solid = root.child("solid");
  EXPECT_EQ(solid.integer("threads"), 2);
  EXPECT_EQ(solid.integer("ranks", 1), 1);
  EXPECT_EQ(solid.child("mesh").path(), "solid.mesh");
  EXPECT_EQ(solid.child("mesh").integer("around"), 10);
  EXPECT_EQ(solid.child("mesh").text("generate"), "ureter");
  EXPECT_DOUBLE_EQ(solid.child("material").quantity("young", Dim::pressure), 5e4);
  EXPECT_DOUBLE_EQ(solid.child("material").quantity("poisson", Dim::none), 0.35);
  EXPECT_FALSE(solid.optional_child("contact_model").has_value());

  const Node coupling = root.child("coupling");
  EXPECT_EQ(coupling.choice("scheme", {"implicit", "explicit"}), "implicit");
  EXPECT_EQ(coupling.choice("predictor", {"none", "linear"}, "none"), "none");
  EXPECT_TRUE(coupling.flag("verbose", false));
  EXPECT_FALSE(coupling.flag("quiet", false));
  EXPECT_EQ(coupling.text("label", "x"), "x");

  EXPECT_EQ(root.texts("diagnostics"), (std::vector<std::string>{"reflux", "bolus_velocity"}));
  const auto probes = root.child("output").list("probes");
  ASSERT_EQ(probes.size(), 1u);
  EXPECT_EQ(probes[0].path(), "output.probes.0");
  EXPECT_EQ(probes[0].quantities("at", Dim::length, 3), (std::vector<double>{0, 0, 10.5}));
  EXPECT_TRUE(root.child("output").list("absent").empty());
}

TEST(Scene, ListItemsAsSingleEntries) {
  const Node solid = load(kScene).root().child("solid");
  const auto effects = solid.list("effects");
  ASSERT_EQ(effects.size(), 4u);
  EXPECT_EQ(effects[2].path(), "solid.effects.2");

  const auto [name, fixed] = effects[0].single_entry();
  EXPECT_EQ(name, "fixed_nodes");
  EXPECT_EQ(fixed.path(), "solid.effects.0.fixed_nodes");
  EXPECT_EQ(fixed.texts("sets"), (std::vector<std::string>{"end_proximal", "end_distal"}));
  fixed.done();
  effects[0].done();

  // "- contact: {}" and "- contact:" both give an empty map.
  for (int i : {2, 3}) {
    const auto [contact_name, contact] = effects[i].single_entry();
    EXPECT_EQ(contact_name, "contact");
    EXPECT_TRUE(contact.raw().IsMap());
    EXPECT_EQ(contact.raw().size(), 0u);
    EXPECT_FALSE(contact.has("anything"));
    contact.done();
  }
}

TEST(Scene, SingleEntryRejectsTwoKeysAndScalars) {
  const Node root = load(R"(
effects:
  - {a: {}, b: {}}
  - contact
  - contact: 3
)")
                        .root();
  const auto effects = root.list("effects");
  const std::string two = error_of([&] { effects[0].single_entry(); });
  EXPECT_TRUE(contains(two, "effects.0: expected exactly one entry, got 2 (a, b)")) << two;
  const std::string scalar = error_of([&] { effects[1].single_entry(); });
  EXPECT_TRUE(contains(scalar, "effects.1: expected one entry")) << scalar;
  const std::string value = error_of([&] { effects[2].single_entry(); });
  EXPECT_TRUE(contains(value, "effects.2.contact: expected a map of settings, got '3'")) << value;
}

TEST(Scene, UnknownKeyDidYouMean) {
  const Node root = load("solid: {mesh: {}, materail: {}, effects: []}\n").root();
  const Node solid = root.child("solid");
  solid.has("mesh");
  EXPECT_FALSE(solid.optional_child("material").has_value());
  solid.list("effects");
  EXPECT_EQ(error_of([&] { solid.done(); }),
            "solid.materail: unknown key; did you mean 'material'? accepted: effects, material, "
            "mesh");
  root.done();
}

TEST(Scene, UnknownKeyWithoutNearMatch) {
  const Node root = load("time: {end: 1 s, zzzzzz: 3}\nextra: {}\n").root();
  const Node time = root.child("time");
  time.quantity("end", Dim::time);
  EXPECT_EQ(error_of([&] { time.done(); }), "time.zzzzzz: unknown key; accepted: end");
  EXPECT_EQ(error_of([&] { root.done(); }), "extra: unknown key; accepted: time");
  const Node empty = load("contact: {x: 1}\n").root().child("contact");
  EXPECT_EQ(error_of([&] { empty.done(); }), "contact.x: unknown key; this section takes no keys");
}

TEST(Scene, CopiesShareTheAskedSet) {
  const Node root = load("a: {b: 1, c: 2}\n").root();
  const Node first = root.child("a");
  const Node second = root.child("a");
  first.integer("b");
  second.integer("c");
  EXPECT_EQ(error_of([&] { first.done(); }), "");
  EXPECT_EQ(error_of([&] { root.done(); }), "");
}

TEST(Scene, TypeErrorsNameThePath) {
  const Node root = load(R"(
solid:
  mesh: {around: ten, generate: [a], at: [1 cm, 2 cm], ratio: 1.5}
  material: 3
  flagged: maybe
  effects: {a: 1}
  young: 5 kpa
  pos: [1 cm, 2 s, 3 cm]
time: {solid_dt: fast}
coupling: {scheme: implict}
)")
                        .root();
  const Node solid = root.child("solid");
  const Node mesh = solid.child("mesh");
  EXPECT_EQ(error_of([&] { mesh.integer("around"); }),
            "solid.mesh.around: expected an integer, got 'ten'");
  EXPECT_EQ(error_of([&] { mesh.integer("ratio"); }),
            "solid.mesh.ratio: expected an integer, got '1.5'");
  EXPECT_TRUE(contains(error_of([&] { mesh.text("generate"); }),
                       "solid.mesh.generate: expected a value, got a list"));
  EXPECT_TRUE(contains(error_of([&] { mesh.quantity("at", Dim::length); }),
                       "solid.mesh.at: expected a length (cm, mm, m, um), got a list"));
  EXPECT_EQ(error_of([&] { mesh.quantities("at", Dim::length, 3); }),
            "solid.mesh.at: expected 3 values, got 2");
  EXPECT_TRUE(contains(error_of([&] { mesh.integer("missing"); }),
                       "solid.mesh.missing: missing; expected an integer"));
  EXPECT_TRUE(contains(error_of([&] { solid.child("material"); }),
                       "solid.material: expected a map of settings, got '3'"));
  EXPECT_TRUE(contains(error_of([&] { solid.child("absent"); }), "solid.absent: missing"));
  EXPECT_TRUE(contains(error_of([&] { solid.flag("flagged", false); }),
                       "solid.flagged: expected true or false"));
  EXPECT_TRUE(contains(error_of([&] { solid.list("effects"); }), "solid.effects: expected a list"));
  EXPECT_EQ(error_of([&] { solid.quantity("young", Dim::pressure); }),
            "solid.young: '5 kpa' — unknown unit 'kpa'; accepted: Ba, Pa, kPa, MPa, mmHg, "
            "cmH2O, dyn/cm2");
  EXPECT_TRUE(contains(error_of([&] { solid.quantities("pos", Dim::length); }),
                       "solid.pos.1: '2 s' — 's' is a time, expected a length"));

  const std::string word = error_of(
      [&] { root.child("time").quantity_or_word("solid_dt", Dim::time, "auto", std::nullopt); });
  EXPECT_TRUE(contains(word, "time.solid_dt: 'fast' — not a number")) << word;
  EXPECT_TRUE(contains(word, "accepted: s, ms, us, min")) << word;
  EXPECT_TRUE(contains(word, "'auto'")) << word;

  EXPECT_EQ(error_of([&] {
              root.child("coupling").choice("scheme", {"implicit", "explicit"});
            }),
            "coupling.scheme: unknown value 'implict'; did you mean 'implicit'? accepted: "
            "implicit, explicit");
}

TEST(Scene, OverridesIntoMapsAndListItems) {
  const Scene scene = load(kScene, {"time.end=2 s", "solid.material.young=3000 Ba",
                                    "solid.effects.1.intra_abdominal_pressure.pressure=1 kPa",
                                    "output.probes.0.at=[0,0,1]", "fluid.ranks=4"});
  const Node root = scene.root();
  EXPECT_DOUBLE_EQ(root.child("time").quantity("end", Dim::time), 2.0);
  EXPECT_DOUBLE_EQ(root.child("solid").child("material").quantity("young", Dim::pressure), 3000.0);
  const auto effects = root.child("solid").list("effects");
  EXPECT_DOUBLE_EQ(effects[1].single_entry().second.quantity("pressure", Dim::pressure), 1e4);
  EXPECT_EQ(root.child("output").list("probes")[0].quantities("at", Dim::length, 3),
            (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(root.child("fluid").integer("ranks"), 4);
  // Values that contain '=' keep everything after the first one.
  EXPECT_EQ(load("a: {b: x}\n", {"a.b=c=d"}).root().child("a").text("b"), "c=d");
  // An override into a null map ("contact:") turns it into a map.
  const auto contact = load(kScene, {"solid.effects.3.contact.stiffness=5 N/m"})
                           .root()
                           .child("solid")
                           .list("effects")[3]
                           .single_entry()
                           .second;
  EXPECT_DOUBLE_EQ(contact.quantity("stiffness", Dim::stiffness), 5000.0);
}

TEST(Scene, OverrideOfMisspelledKeyIsCaughtByDone) {
  const Node root = load(kScene, {"time.edn=2 s"}).root();
  const Node time = root.child("time");
  time.quantity("end", Dim::time);
  time.quantity("fluid_dt", Dim::time);
  time.quantity_or_word("solid_dt", Dim::time, "auto", std::nullopt);
  EXPECT_EQ(error_of([&] { time.done(); }),
            "time.edn: unknown key; did you mean 'end'? accepted: end, fluid_dt, solid_dt");
}

TEST(Scene, OverrideErrorsNameTheOverride) {
  const std::string range = error_of([] { load(kScene, {"solid.effects.7.contact.x=1"}); });
  EXPECT_TRUE(contains(range, "override 'solid.effects.7.contact.x=1'")) << range;
  EXPECT_TRUE(contains(range, "index 7 is out of range for 'solid.effects' (4 items)")) << range;

  const std::string scalar = error_of([] { load(kScene, {"solid.threads.x=1"}); });
  EXPECT_TRUE(contains(scalar, "override 'solid.threads.x=1'")) << scalar;
  EXPECT_TRUE(contains(scalar, "'solid.threads' is a value ('2')")) << scalar;

  const std::string word = error_of([] { load(kScene, {"solid.effects.first=1"}); });
  EXPECT_TRUE(contains(word, "'solid.effects' is a list; use an index 0..3")) << word;

  EXPECT_TRUE(contains(error_of([] { load(kScene, {"time.end"}); }),
                       "override 'time.end': expected key.path=value"));
  EXPECT_TRUE(contains(error_of([] { load(kScene, {"time..end=1"}); }), "empty segment"));
  EXPECT_TRUE(contains(error_of([] { load(kScene, {"time.end=[1, 2"}); }),
                       "override 'time.end=[1, 2': the value is not valid YAML"));
}

TEST(Scene, OverridesDoNotAliasAnchors) {
  const Scene scene = load("a: &shared {x: 1}\nb: *shared\n", {"a.x=2"});
  const Node root = scene.root();
  EXPECT_EQ(root.child("a").integer("x"), 2);
  EXPECT_EQ(root.child("b").integer("x"), 1);
}

TEST(Scene, HashNameAndDump) {
  const fs::path file = write_scene("time: {end: 1 s}\n");
  const Scene plain = Scene::load(file, {});
  EXPECT_EQ(plain.name(), file.stem().string());
  EXPECT_EQ(plain.file(), file);
  EXPECT_EQ(plain.hash().size(), 16u);
  EXPECT_EQ(plain.hash().find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(Scene::load(file, {}).hash(), plain.hash());
  const Scene changed = Scene::load(file, {"time.end=2 s"});
  EXPECT_NE(changed.hash(), plain.hash());
  EXPECT_TRUE(contains(changed.dump(), "2 s"));
  // The dump reads back as the same scene.
  const Scene again = Scene::load(write_scene(changed.dump(), "_dump"), {});
  EXPECT_EQ(again.hash(), changed.hash());
}

TEST(Scene, LoadErrors) {
  EXPECT_EQ(error_of([] { Scene::load("x.yaml", {}); }), "scene file 'x.yaml' not found");
  const fs::path bad = write_scene("time: {end: 1 s\nfluid: [\n");
  const std::string syntax = error_of([&] { Scene::load(bad, {}); });
  EXPECT_TRUE(contains(syntax, bad.string())) << syntax;
  EXPECT_TRUE(contains(syntax, "line ")) << syntax;
  EXPECT_TRUE(contains(error_of([] { load("- a\n- b\n"); }), "expected a map of sections"));
  // An empty file is an empty scene.
  EXPECT_EQ(error_of([] { load("").root().done(); }), "");
}

TEST(Scene, DidYouMean) {
  EXPECT_EQ(did_you_mean("materail", {"mesh", "material", "effects"}), "material");
  EXPECT_EQ(did_you_mean("kpa", {"Ba", "Pa", "kPa"}), "kPa");
  EXPECT_EQ(did_you_mean("zzzzzz", {"mesh", "material"}), "");
  EXPECT_EQ(did_you_mean("x", {}), "");
}

// A named resolution's entries are overrides; the command line's --set wins over them.
TEST(SceneResolution, PresetAppliesAndSetWins) {
  const char* text = R"(
scene: r
resolution: coarse
resolutions:
  coarse: {fluid.grid.cells: [8, 8, 16], solid.mesh.resolution: mesh5}
  thesis: {fluid.grid.cells: [64, 448, 680], solid.mesh.resolution: mesh4}
fluid: {grid: {cells: [1, 1, 1]}}
solid: {mesh: {resolution: mesh1}}
)";
  const Scene coarse = load(text);
  EXPECT_EQ(coarse.root().child("fluid").child("grid").quantities("cells", Dim::none, 3)[2], 16);
  EXPECT_EQ(coarse.root().child("solid").child("mesh").text("resolution"), "mesh5");
  EXPECT_FALSE(coarse.root().raw()["resolutions"].IsDefined());
  const Scene thesis = load(text, {"resolution=thesis", "solid.mesh.resolution=mesh3"});
  EXPECT_EQ(thesis.root().child("fluid").child("grid").quantities("cells", Dim::none, 3)[1], 448);
  EXPECT_EQ(thesis.root().child("solid").child("mesh").text("resolution"), "mesh3");
  EXPECT_NE(coarse.hash(), thesis.hash());
  const std::string unknown = error_of([&] { load(text, {"resolution=fine"}); });
  EXPECT_TRUE(
      contains(unknown, "'fine' is not one of the scene's resolutions; accepted: coarse, thesis"))
      << unknown;
  const std::string none = error_of([] { load("scene: r\nresolution: thesis\n"); });
  EXPECT_TRUE(contains(none, "names no resolutions")) << none;
}

}  // namespace
}  // namespace urosim
