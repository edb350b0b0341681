#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

// Runs the real `meko simulate` binary on the sample scenes and checks its outputs and exit codes.

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

class Simulate : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir =
            fs::temp_directory_path() /
            ("meko_simulate_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // Runs `meko simulate ARGS`; returns the exit code, stderr in `err`.
    int simulate(const std::string& args)
    {
        const std::string command = std::string("\"") + MEKO_CLI + "\" simulate " + args + " 2> \"" +
                                    (dir / "stderr.txt").string() + "\"";
        const int status = std::system(command.c_str());
        err = read_text(dir / "stderr.txt");
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    static std::string sample(const std::string& name)
    {
        return "\"" + (fs::path(MEKO_SAMPLES_DIR) / "scenes" / name).string() + "\"";
    }
    std::string out(const std::string& name) const { return "\"" + (dir / name).string() + "\""; }

    fs::path dir;
    std::string err;
};

TEST_F(Simulate, WritesTheDocumentedState)
{
    ASSERT_EQ(simulate(sample("drop.scene.json") + " --steps 240 --out " + out("state.json") + " --trace " +
                       out("trace.jsonl")),
              0)
        << err;
    const auto state = nlohmann::json::parse(read_text(dir / "state.json"));
    EXPECT_EQ(state["steps"], 240);
    EXPECT_NEAR(state["time"].get<double>(), 2.0, 1e-9);
    EXPECT_EQ(state["integrator"], "symplectic-euler");
    EXPECT_EQ(state["body_contact"], true); // the scene does not say, so on
    EXPECT_TRUE(state["kinetic_energy"].is_number());
    EXPECT_TRUE(state["potential_energy"].is_number());
    ASSERT_EQ(state["bodies"].size(), 1u);
    const auto& body = state["bodies"][0];
    ASSERT_GT(body["particles"].size(), 3u);
    EXPECT_EQ(body["particles"].size(), body["velocities"].size());
    for (const auto& p : body["particles"]) EXPECT_GT(p[1].get<double>(), 0.0); // above the floor
    for (const char* key : {"area", "rest_area", "perimeter", "rest_perimeter"})
        EXPECT_GT(body[key].get<double>(), 0.0);
    for (const char* key : {"attachments", "pins", "broken_attachments", "torn_springs"})
        EXPECT_EQ(state[key], 0);

    std::ifstream trace(dir / "trace.jsonl");
    std::string line;
    int lines = 0;
    while (std::getline(trace, line)) {
        const auto metrics = nlohmann::json::parse(line);
        EXPECT_EQ(metrics["step"], ++lines);
        EXPECT_TRUE(metrics.contains("kinetic_energy"));
        EXPECT_TRUE(metrics["contacts"].is_number_unsigned());
        EXPECT_EQ(metrics["body_contacts"], 0); // one body: nothing to touch
        EXPECT_EQ(metrics["broken_attachments"], 0);
        EXPECT_EQ(metrics["torn_springs"], 0);
        EXPECT_EQ(metrics["bodies"].size(), 1u);
    }
    EXPECT_EQ(lines, 240);
}

TEST_F(Simulate, SameSceneTwiceGivesByteIdenticalStates)
{
    for (const char* integrator : {"symplectic-euler", "rk4"}) {
        const std::string args = sample("terrain.scene.json") + " --seconds 1.5 --integrator " + integrator;
        ASSERT_EQ(simulate(args + " --out " + out("a.json")), 0) << err;
        ASSERT_EQ(simulate(args + " --out " + out("b.json")), 0) << err;
        const std::string a = read_text(dir / "a.json");
        EXPECT_FALSE(a.empty());
        EXPECT_EQ(a, read_text(dir / "b.json")) << integrator;
        EXPECT_EQ(nlohmann::json::parse(a)["integrator"], integrator);
    }
}

TEST_F(Simulate, OverridesStepSettings)
{
    ASSERT_EQ(
        simulate(sample("drop.scene.json") + " --seconds 0.5 --dt 0.01 --substeps 2 --out " + out("s.json")),
        0)
        << err;
    const auto state = nlohmann::json::parse(read_text(dir / "s.json"));
    EXPECT_EQ(state["steps"], 50);
    EXPECT_NEAR(state["time"].get<double>(), 0.5, 1e-12);
}

TEST_F(Simulate, AutoSubstepsByDefaultAndOneWarningLineWhenTooFew)
{
    ASSERT_EQ(simulate(sample("stiff30hz.scene.json") + " --seconds 1 --out " + out("auto.json")), 0) << err;
    EXPECT_EQ(err, "");
    const auto automatic = nlohmann::json::parse(read_text(dir / "auto.json"));
    EXPECT_GT(automatic["substeps"].get<int>(), 1); // the scene's 30 Hz frame is beyond the stable step
    EXPECT_TRUE(std::isfinite(automatic["kinetic_energy"].get<double>()));

    ASSERT_EQ(simulate(sample("stiff30hz.scene.json") + " --seconds 1 --substeps 1 --out " + out("one.json")),
              0)
        << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("warning: body 0"), std::string::npos) << err;
    EXPECT_NE(err.find(std::to_string(automatic["substeps"].get<int>()) + " substeps"), std::string::npos)
        << err;

    ASSERT_EQ(simulate(sample("stiff30hz.scene.json") + " --seconds 1 --integrator implicit-euler --out " +
                       out("implicit.json")),
              0)
        << err;
    EXPECT_EQ(nlohmann::json::parse(read_text(dir / "implicit.json"))["substeps"], 1);
}

// Body contacts per frame of the pile sample, with --body-contact on (the scene's setting) or off.
struct PileRun {
    nlohmann::json state;
    long long body_contacts = 0; // summed over the frames
    double top_body_y = 0.0;     // the highest body's centre of mass at the end
};

TEST_F(Simulate, BodyContactCanBeSwitchedOff)
{
    auto run = [&](const std::string& flag) {
        PileRun r;
        EXPECT_EQ(simulate(sample("pile.scene.json") + " --seconds 3 " + flag + " --out " +
                           out("state.json") + " --trace " + out("trace.jsonl")),
                  0)
            << err;
        r.state = nlohmann::json::parse(read_text(dir / "state.json"));
        std::ifstream trace(dir / "trace.jsonl");
        std::string line;
        while (std::getline(trace, line))
            r.body_contacts += nlohmann::json::parse(line)["body_contacts"].get<long long>();
        for (const auto& body : r.state["bodies"])
            r.top_body_y = std::max(r.top_body_y, body["center_of_mass"][1].get<double>());
        return r;
    };
    const PileRun off = run("--body-contact off");
    EXPECT_EQ(off.state["body_contact"], false);
    EXPECT_EQ(off.body_contacts, 0);
    ASSERT_EQ(off.state["bodies"].size(), 5u);
    // Without body contact every body falls through the others to the floor.
    EXPECT_LT(off.top_body_y, 1.0);

    const PileRun on = run("");
    EXPECT_EQ(on.state["body_contact"], true);
    EXPECT_EQ(run("--body-contact on").state, on.state); // "on" is the scene's own setting
    EXPECT_GT(on.body_contacts, 0);
    // With it they pile up: the highest body rests well above the floor.
    EXPECT_GT(on.top_body_y, 1.5);
}

// --remove destroys a scene body mid-run: the trace has one body fewer from that frame on, the
// state lists the bodies left by their scene index, and the bodies that stood on it fall.
TEST_F(Simulate, RemoveDestroysABodyMidRunAndTheOutputsNameTheBodiesLeft)
{
    ASSERT_EQ(simulate(sample("pile.scene.json") + " --seconds 3 --out " + out("kept.json")), 0) << err;
    const nlohmann::json kept = nlohmann::json::parse(read_text(dir / "kept.json"));
    ASSERT_EQ(kept["bodies"].size(), 5u);
    // The lowest body at t = 3 s, removed at 1.5 s, when the pile has settled.
    std::size_t lowest = 0;
    for (std::size_t k = 0; k < 5; ++k)
        if (kept["bodies"][k]["center_of_mass"][1] < kept["bodies"][lowest]["center_of_mass"][1]) lowest = k;
    ASSERT_EQ(simulate(sample("pile.scene.json") + " --seconds 3 --remove " + std::to_string(lowest) +
                       "@1.5 --out " + out("state.json") + " --trace " + out("trace.jsonl") + " --frames " +
                       out("frames") + " --frame-every 120"),
              0)
        << err;
    const nlohmann::json state = nlohmann::json::parse(read_text(dir / "state.json"));
    ASSERT_EQ(state["bodies"].size(), 4u);
    ASSERT_EQ(state["removed"].size(), 1u);
    EXPECT_EQ(state["removed"][0]["scene_body"], lowest);
    std::vector<std::size_t> left;
    for (const auto& body : state["bodies"]) left.push_back(body["scene_body"].get<std::size_t>());
    EXPECT_EQ(std::count(left.begin(), left.end(), lowest), 0);
    EXPECT_TRUE(std::is_sorted(left.begin(), left.end())) << "the bodies left keep the scene's order";
    std::ifstream trace(dir / "trace.jsonl");
    std::string line;
    std::size_t before = 0, after = 0;
    while (std::getline(trace, line)) {
        const nlohmann::json frame = nlohmann::json::parse(line);
        (frame["time"].get<double>() < 1.5 - 1e-9 ? before : after) += 1;
        EXPECT_EQ(frame["bodies"].size(), frame["time"].get<double>() < 1.5 - 1e-9 ? 5u : 4u) << line;
    }
    EXPECT_GT(before, 0u);
    EXPECT_GT(after, 0u);
    EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000360.png")) << "frames drawn after the removal";
    // Something rested on the removed body: the pile ends lower than without the removal.
    double kept_top = 0.0, removed_top = 0.0;
    for (const auto& body : kept["bodies"])
        kept_top = std::max(kept_top, body["center_of_mass"][1].get<double>());
    for (const auto& body : state["bodies"])
        removed_top = std::max(removed_top, body["center_of_mass"][1].get<double>());
    EXPECT_LT(removed_top, kept_top - 0.1);
}

TEST_F(Simulate, BodyModelsApplyToEveryBody)
{
    auto state = [&](const std::string& flags) {
        EXPECT_EQ(
            simulate(sample("drop.scene.json") + " --seconds 2 " + flags + " --out " + out("state.json")), 0)
            << err;
        return nlohmann::json::parse(read_text(dir / "state.json"));
    };
    const nlohmann::json plain = state("");
    const nlohmann::json gas = state("--pressure 800");
    const nlohmann::json jelly = state("--shape-stiffness 1 --shape-linear 0.5");
    EXPECT_EQ(plain["bodies"][0]["pressure"], 0.0);
    EXPECT_EQ(gas["bodies"][0]["pressure"], 800.0);
    EXPECT_EQ(jelly["bodies"][0]["shape_stiffness"], 1.0);
    EXPECT_EQ(jelly["bodies"][0]["shape_linear"], 0.5);
    // At rest on the floor the gas holds more of the area than the springs alone.
    const auto area_loss = [](const nlohmann::json& s) {
        const auto& b = s["bodies"][0];
        return std::abs(b["area"].get<double>() - b["rest_area"].get<double>()) /
               b["rest_area"].get<double>();
    };
    EXPECT_LT(area_loss(gas), area_loss(plain));
    EXPECT_NE(gas["bodies"][0]["particles"], plain["bodies"][0]["particles"]);
}

// The tearing sample: the trace counts per frame what broke and tore, the state sums them up.
TEST_F(Simulate, TraceAndStateCountBrokenAttachmentsAndTornSprings)
{
    ASSERT_EQ(simulate(sample("tear.scene.json") + " --seconds 3 --out " + out("state.json") + " --trace " +
                       out("trace.jsonl")),
              0)
        << err;
    const auto state = nlohmann::json::parse(read_text(dir / "state.json"));
    std::ifstream trace(dir / "trace.jsonl");
    std::string line;
    std::size_t broken = 0, torn = 0, frames_tearing = 0;
    while (std::getline(trace, line)) {
        const auto frame = nlohmann::json::parse(line);
        broken += frame["broken_attachments"].get<std::size_t>();
        torn += frame["torn_springs"].get<std::size_t>();
        frames_tearing += frame["torn_springs"].get<std::size_t>() > 0;
    }
    EXPECT_EQ(broken, 1u); // the rope with a max_force
    EXPECT_GT(torn, 5u);
    EXPECT_GT(frames_tearing, 1u) << "it tears over several frames, not at once";
    EXPECT_EQ(state["broken_attachments"], broken);
    EXPECT_EQ(state["torn_springs"], torn);
    EXPECT_EQ(state["attachments"], 1);
    EXPECT_EQ(state["pins"], 0);
}

// The platformer sample: the jelly lands on the moving platform and rides it, the square falls past
// the spinning paddle into the goal sensor; the trace names each in its scene list.
TEST_F(Simulate, ThePlatformerTracesContactsWithMovingObstaclesAndTheGoalSensor)
{
    ASSERT_EQ(simulate(sample("platformer.scene.json") + " --seconds 4 --out " + out("state.json") +
                       " --trace " + out("trace.jsonl")),
              0)
        << err;
    std::ifstream trace(dir / "trace.jsonl");
    std::string line;
    int platform_begins = 0, goal_enters = 0, floor_begins = 0;
    while (std::getline(trace, line)) {
        const auto frame = nlohmann::json::parse(line);
        if (!frame.contains("events")) continue;
        const auto& events = frame["events"];
        for (const auto& e : events.value("contact_begins", nlohmann::json::array())) {
            if (e.value("kinematic_obstacle", -1) == 0 && e["body"] == 0) ++platform_begins;
            if (e.contains("obstacle")) ++floor_begins;
            EXPECT_GE(e["approach_speed"].get<double>(), 0.0);
        }
        for (const auto& e : events.value("sensor_enters", nlohmann::json::array()))
            if (e.value("sensor", -1) == 0 && e["visitor"] == 2) ++goal_enters;
    }
    EXPECT_GE(platform_begins, 1);
    EXPECT_GE(floor_begins, 1);
    EXPECT_EQ(goal_enters, 1);
    const auto state = nlohmann::json::parse(read_text(dir / "state.json"));
    // Carried by the platform from x = -2.5 toward +2.5.
    EXPECT_GT(state["bodies"][0]["center_of_mass"][0].get<double>(), -1.5);
}

// The car sample's wheels carry a torque: simulate applies it, so the car drives off to the right.
TEST_F(Simulate, SceneTorquesDriveTheCar)
{
    ASSERT_EQ(simulate(sample("car.scene.json") + " --seconds 3 --out " + out("state.json")), 0) << err;
    const auto state = nlohmann::json::parse(read_text(dir / "state.json"));
    ASSERT_EQ(state["bodies"].size(), 3u);
    EXPECT_EQ(state["attachments"], 4);
    EXPECT_GT(state["bodies"][0]["center_of_mass"][0].get<double>(), 0.0); // it started at x = -5.5
}

TEST_F(Simulate, ErrorsAreOneLineNamingTheProblemAndWriteNothing)
{
    const struct {
        std::string args;
        std::string named;
    } cases[] = {
        {"\"" + (dir / "missing.scene.json").string() + "\"", "missing.scene.json"},
        {sample("drop.scene.json") + " --integrator rk3", "rk3"},
        {sample("drop.scene.json") + " --dt -1", "--dt"},
        {sample("drop.scene.json") + " --substeps 0", "--substeps"},
        {sample("drop.scene.json") + " --substeps many", "--substeps"},
        {sample("drop.scene.json") + " --steps 5 --seconds 1", "--steps"},
        {sample("drop.scene.json") + " --body-contact maybe", "--body-contact"},
        {sample("drop.scene.json") + " --pressure -5", "--pressure"},
        {sample("drop.scene.json") + " --shape-stiffness 1.5", "--shape-stiffness"},
        {sample("drop.scene.json") + " --shape-linear -1", "--shape-linear"},
        {sample("drop.scene.json") + " --remove 0", "--remove"},
        {sample("drop.scene.json") + " --remove 0@soon", "--remove"},
        {sample("drop.scene.json") + " --remove 1@0.5", "the scene has 1 bodies"},
        {sample("pile.scene.json") + " --remove 2@0.5 --remove 2@1", "removed twice"},
    };
    for (const auto& c : cases) {
        EXPECT_NE(simulate(c.args + " --out " + out("state.json")), 0) << c.args;
        EXPECT_NE(err.find(c.named), std::string::npos) << err;
        EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
        EXPECT_FALSE(fs::exists(dir / "state.json")) << c.args;
    }
}

TEST_F(Simulate, BadSceneFieldIsNamedAndAnOldOutputSurvives)
{
    std::ofstream(dir / "bad.scene.json")
        << R"({"format": "meko-scene", "version": 1, "dt": -0.5, "bodies": []})";
    std::ofstream(dir / "state.json") << "previous";
    EXPECT_NE(simulate("\"" + (dir / "bad.scene.json").string() + "\" --out " + out("state.json")), 0);
    EXPECT_NE(err.find("dt"), std::string::npos) << err;
    EXPECT_NE(err.find("bad.scene.json"), std::string::npos) << err;
    EXPECT_EQ(read_text(dir / "state.json"), "previous");
}

TEST_F(Simulate, MissingAssetIsNamed)
{
    std::ofstream(dir / "lost.scene.json")
        << R"({"format": "meko-scene", "version": 1, "bodies": [{"asset": "gone.meko", "position": [0, 1]}]})";
    EXPECT_NE(simulate("\"" + (dir / "lost.scene.json").string() + "\" --out " + out("state.json")), 0);
    EXPECT_NE(err.find("gone.meko"), std::string::npos) << err;
}

} // namespace
