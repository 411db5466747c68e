// Scene-lights files (docs/lights.md, src/breach/assets/lights_json.h): every rule of the parser with its crafted file
// in tests/corpus/lights/ and the exact message, every default, applyLights, and the example files of assets/lights/.
#include "breach/assets/lights_json.h"

#include "breach/assets/synthetic.h"

#include <gtest/gtest.h>

#include "fifo.h"

#include <filesystem>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>

namespace {

const std::string kLightsCorpus = BREACH_SOURCE_DIR "/tests/corpus/lights/";
const std::string kAssets = BREACH_SOURCE_DIR "/assets/lights/";
const char* const kEveryLightKey =
    "unknown key (expected name, type, position, color, intensity, range, direction, innerConeAngle, outerConeAngle, "
    "castShadows)";

struct Bad {
    const char* file;
    const char* error; // after "<path>: "
};

const Bad kBad[] = {
    {"empty.json", "json: parse error at line 1, column 1: syntax error while parsing value - unexpected end of input; "
                   "expected '[', '{', or a literal"},
    {"truncated.json", "json: parse error at line 1, column 67: syntax error while parsing array - unexpected end of "
                       "input; expected ']'"},
    {"trailing_garbage.json", "json: parse error at line 1, column 16: syntax error while parsing value - invalid "
                              "literal; last read: '1} x'; expected end of input"},
    {"infinity_literal.json", "json: parse error at line 1, column 81: syntax error while parsing value - invalid "
                              "literal; last read: '\"intensity\": I'"},
    {"number_overflow.json", "json: number overflow parsing '1e400'"},
    {"nested_too_deep.json", "json: nested deeper than 8 levels at byte 37"},
    {"not_an_object.json", "json: the document is not an object"},
    {"duplicate_key.json", "lights[0].position: duplicate key"},
    {"version_missing.json", "version: required property missing"},
    {"version_2.json", "version: 2 is not supported (this build reads version 1)"},
    {"version_float.json", "version: expected the integer 1"},
    {"unknown_root_key.json", "ligths: unknown key (expected version, description, sun, lights, replace)"},
    {"unknown_light_key.json", "lights[0].colour: unknown key (expected name, type, position, color, intensity, range, "
                               "direction, innerConeAngle, outerConeAngle, castShadows)"},
    // The key's ESC byte is escaped, so that the message cannot clear a terminal.
    {"unknown_key_control_bytes.json", "lights[0].\\x1b[2J: unknown key (expected name, type, position, color, "
                                       "intensity, range, direction, innerConeAngle, outerConeAngle, castShadows)"},
    {"sun_unknown_key.json", "sun.position: unknown key (expected name, direction, color, intensity, castShadows)"},
    {"description_not_string.json", "description: expected a string"},
    {"replace_not_bool.json", "replace: expected true or false"},
    {"lights_not_array.json", "lights: expected an array of objects"},
    {"light_not_object.json", "lights[1]: expected an object"},
    {"type_missing.json", "lights[0].type: required property missing"},
    {"type_directional.json", "lights[0].type: expected \"point\" or \"spot\", got 'directional' (the directional light "
                              "of a lights file is its \"sun\")"},
    {"name_control_chars.json", "lights[0].name: expected a string of at most 256 bytes without control characters"},
    {"position_missing.json", "lights[0].position: required property missing"},
    {"position_2_numbers.json", "lights[3].position: expected 3 finite numbers"},
    {"position_string.json", "lights[0].position: expected 3 finite numbers"},
    {"position_out_of_range.json", "lights[0].position: expected 3 finite numbers in -1e9..1e9"},
    {"color_out_of_range.json", "lights[0].color: expected 3 numbers in 0..1"},
    {"intensity_negative.json", "lights[0].intensity: expected a number in 0..1e9"},
    {"intensity_string.json", "lights[0].intensity: expected a number in 0..1e9"},
    {"range_zero.json", "lights[0].range: expected a number > 0 and <= 1e9"},
    {"point_with_direction.json", "lights[0].direction: only spot lights have a direction"},
    {"point_with_cone.json", "lights[0].outerConeAngle: only spot lights have cone angles"},
    {"spot_direction_missing.json", "lights[0].direction: required property missing"},
    {"direction_zero.json", "lights[0].direction: must not be the zero vector"},
    {"cone_inner_not_below_outer.json", "lights[0]: needs 0 <= innerConeAngle < outerConeAngle <= pi/2, got 0.6 and 0.5"},
    {"cone_outer_past_half_pi.json", "lights[0]: needs 0 <= innerConeAngle < outerConeAngle <= pi/2, got 0 and 2"},
    {"cone_inner_negative.json", "lights[0]: needs 0 <= innerConeAngle < outerConeAngle <= pi/2, got -0.1 and 0.785398"},
    {"cast_shadows_not_bool.json", "lights[0].castShadows: expected true or false"},
    {"sun_not_object.json", "sun: expected an object"},
    {"sun_direction_missing.json", "sun.direction: required property missing"},
    {"sun_direction_zero.json", "sun.direction: must not be the zero vector"},
    {"sun_intensity_huge.json", "sun.intensity: expected a number in 0..1e9"},
};

const char* const kValid[] = {"valid_minimal.json", "valid_defaults.json", "valid_every_key.json"};

class BadLightsFile : public testing::TestWithParam<Bad> {};

TEST_P(BadLightsFile, FailsWithExactMessageAndEmptyResult) {
    const std::string path = kLightsCorpus + GetParam().file;
    breach::LightsFile file;
    file.lights.resize(2); // must be cleared, not left half-written
    file.replace = true;
    const breach::ImportResult r = breach::parseLightsFile(path, file);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, path + ": " + GetParam().error);
    EXPECT_TRUE(file.lights.empty() && !file.sun && !file.replace && file.source.empty());
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadLightsFile, testing::ValuesIn(kBad), [](const testing::TestParamInfo<Bad>& info) {
    std::string name = info.param.file;
    for (char& c : name)
        if (!isalnum(uint8_t(c))) c = '_';
    return name;
});

TEST(LightsCorpus, EveryFileIsTestedAndTheCountIsPrinted) {
    std::set<std::string> files;
    ASSERT_TRUE(std::filesystem::is_directory(kLightsCorpus));
    for (const auto& e : std::filesystem::directory_iterator(kLightsCorpus)) {
        const std::string n = e.path().filename().string();
        if (n.size() > 5 && n.substr(n.size() - 5) == ".json") files.insert(n);
    }
    std::set<std::string> named;
    for (const Bad& b : kBad) named.insert(b.file);
    for (const char* v : kValid) named.insert(v);
    for (const std::string& f : files) EXPECT_TRUE(named.count(f)) << f << " is in tests/corpus/lights but no test reads it";
    for (const std::string& f : named) EXPECT_TRUE(files.count(f)) << f << " is named by a test but not in tests/corpus/lights";
    std::printf("lights corpus: %zu files: %zu rejected with the exact message asserted, %zu valid\n", files.size(),
                std::size(kBad), std::size(kValid));
}

breach::LightsFile parse(const std::string& path) {
    breach::LightsFile file;
    const breach::ImportResult r = breach::parseLightsFile(path, file);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.warnings.empty());
    return file;
}

TEST(LightsJson, MinimalFileHasNothingAndChangesNothing) {
    const breach::LightsFile file = parse(kLightsCorpus + "valid_minimal.json");
    EXPECT_EQ(file.source, kLightsCorpus + "valid_minimal.json");
    EXPECT_FALSE(file.sun);
    EXPECT_TRUE(file.lights.empty());
    EXPECT_FALSE(file.replace);
}

TEST(LightsJson, EveryDefault) {
    const breach::LightsFile file = parse(kLightsCorpus + "valid_defaults.json");
    EXPECT_FALSE(file.replace);
    EXPECT_FALSE(file.sun);
    ASSERT_EQ(file.lights.size(), 2u);
    const breach::Light& point = file.lights[0];
    EXPECT_EQ(point.name, "valid_defaults.json:lights[0]");
    EXPECT_EQ(point.type, breach::LightType::Point);
    EXPECT_EQ(point.position, glm::dvec3(0, 1, 0));
    EXPECT_EQ(point.color, glm::vec3(1)); // KHR_lights_punctual defaults
    EXPECT_EQ(point.intensity, 1.0f);
    EXPECT_EQ(point.range, 0.0f); // infinite
    EXPECT_FALSE(point.castShadows);
    const breach::Light& spot = file.lights[1];
    EXPECT_EQ(spot.name, "valid_defaults.json:lights[1]");
    EXPECT_EQ(spot.type, breach::LightType::Spot);
    EXPECT_EQ(spot.direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(spot.innerCone, 0.0f);
    EXPECT_EQ(spot.outerCone, float(3.14159265358979 / 4));
    EXPECT_EQ(spot.range, 0.0f);
    EXPECT_FALSE(spot.castShadows);

    // The sun's own defaults: colour 1, intensity 1 lux, casting shadows, named "sun".
    const std::string text = R"({"version": 1, "sun": {"direction": [1, -1, 0]}})";
    breach::LightsFile withSun;
    ASSERT_TRUE(breach::parseLightsJson(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "mem.json", withSun).ok);
    ASSERT_TRUE(withSun.sun);
    EXPECT_EQ(withSun.sun->type, breach::LightType::Directional);
    EXPECT_EQ(withSun.sun->name, "sun");
    EXPECT_EQ(withSun.sun->color, glm::vec3(1));
    EXPECT_EQ(withSun.sun->intensity, 1.0f);
    EXPECT_TRUE(withSun.sun->castShadows);
    EXPECT_NEAR(withSun.sun->direction.x, 0.70710678f, 1e-7f);
    EXPECT_NEAR(withSun.sun->direction.y, -0.70710678f, 1e-7f);
}

TEST(LightsJson, EveryKeyGiven) {
    const breach::LightsFile file = parse(kLightsCorpus + "valid_every_key.json");
    EXPECT_TRUE(file.replace);
    ASSERT_TRUE(file.sun);
    EXPECT_EQ(file.sun->name, "noon");
    EXPECT_EQ(file.sun->direction, glm::vec3(0, -1, 0)); // normalised
    EXPECT_EQ(file.sun->color, glm::vec3(1, 0.9f, 0.8f));
    EXPECT_EQ(file.sun->intensity, 5.5f);
    EXPECT_FALSE(file.sun->castShadows);
    ASSERT_EQ(file.lights.size(), 2u);
    const breach::Light& lamp = file.lights[0];
    EXPECT_EQ(lamp.name, "lamp");
    EXPECT_EQ(lamp.type, breach::LightType::Point);
    EXPECT_EQ(lamp.position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(lamp.color, glm::vec3(0.5f, 0.25f, 1));
    EXPECT_EQ(lamp.intensity, 40.0f);
    EXPECT_EQ(lamp.range, 6.0f);
    EXPECT_TRUE(lamp.castShadows);
    const breach::Light& torch = file.lights[1];
    EXPECT_EQ(torch.name, "torch");
    EXPECT_EQ(torch.type, breach::LightType::Spot);
    EXPECT_EQ(torch.position, glm::dvec3(-1e7, 5, 0.5)); // kept in double, far from the origin
    EXPECT_NEAR(torch.direction.x, 0.6f, 1e-7f);
    EXPECT_EQ(torch.direction.y, 0.0f);
    EXPECT_NEAR(torch.direction.z, -0.8f, 1e-7f);
    EXPECT_EQ(torch.color, glm::vec3(0, 1, 0));
    EXPECT_EQ(torch.intensity, 0.0f);
    EXPECT_EQ(torch.range, 1e9f);
    EXPECT_EQ(torch.innerCone, 0.25f);
    EXPECT_EQ(torch.outerCone, float(3.14159265358979 / 2));
    EXPECT_TRUE(torch.castShadows);
}

breach::ImportResult parseText(const std::string& text, breach::LightsFile& out, const breach::LightsLimits& limits = {}) {
    return breach::parseLightsJson(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "mem.json", out, limits);
}

TEST(LightsJson, DirectionsOfExtremeMagnitudeAreNormalised) {
    breach::LightsFile file;
    for (const char* d : {"[1e-300, 0, 0]", "[1e300, 1e300, 0]", "[5e-324, 0, 0]"}) {
        SCOPED_TRACE(d);
        const std::string text = std::string(R"({"version": 1, "sun": {"direction": )") + d + "}}";
        const breach::ImportResult r = parseText(text, file);
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_NEAR(glm::length(file.sun->direction), 1.0f, 1e-6f);
        EXPECT_GT(file.sun->direction.x, 0.7f);
    }
}

TEST(LightsJson, AtMost65536Lights) {
    auto lights = [](int n) {
        std::string text = R"({"version": 1, "lights": [)";
        for (int i = 0; i < n; ++i) text += std::string(i ? "," : "") + R"({"type":"point","position":[0,1,0]})";
        return text + "]}";
    };
    breach::LightsFile file;
    EXPECT_EQ(parseText(lights(65537), file).error, "mem.json: lights: 65537 lights, over the limit of 65536");
    EXPECT_TRUE(file.lights.empty());
    const breach::ImportResult r = parseText(lights(65536), file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(file.lights.size(), 65536u);
}

TEST(LightsJson, ValuesAreCountedBeforeTheDocumentIsBuilt) {
    // 32 values per allowed light (one with every key has 20): a 32 MiB array of zeros would be 16 M values and
    // ~0.5 GB as a DOM; it is refused by the first pass instead, before the unknown key is even looked at.
    breach::LightsLimits limits;
    limits.maxLights = 2; // 2 * 32 + 32 = 96 values
    std::string zeros;
    for (int i = 0; i < 200; ++i) zeros += i ? ",0" : "0";
    breach::LightsFile file;
    EXPECT_EQ(parseText(R"({"version": 1, "x": [)" + zeros + "]}", file, limits).error,
              "mem.json: json: more than 96 values (32 per light allowed)");
    // Two lights with every key fit.
    const std::string full = R"({"name": "a", "type": "spot", "position": [0, 1, 0], "color": [1, 1, 1], "intensity": 1,
        "range": 2, "direction": [0, -1, 0], "innerConeAngle": 0.1, "outerConeAngle": 0.2, "castShadows": true})";
    const std::string sun = R"({"name": "s", "direction": [0, -1, 0], "color": [1, 1, 1], "intensity": 2, "castShadows": true})";
    const breach::ImportResult r = parseText(R"({"version": 1, "description": "d", "replace": true, "sun": )" + sun +
                                                 R"(, "lights": [)" + full + "," + full + "]}",
                                             file, limits);
    EXPECT_TRUE(r.ok) << r.error;
}

TEST(LightsJson, SizeLimitIsCheckedBeforeParsing) {
    breach::LightsLimits limits;
    limits.maxFileBytes = 16;
    breach::LightsFile file;
    EXPECT_EQ(parseText(R"({"version": 1, "lights": []})", file, limits).error,
              "mem.json: file: 28 bytes, over the limit of 16");
    const std::string path = kLightsCorpus + "valid_every_key.json";
    const breach::ImportResult r = breach::parseLightsFile(path, file, limits);
    EXPECT_EQ(r.error.rfind(path + ": file: ", 0), 0u) << r.error;
    EXPECT_NE(r.error.find(" bytes, over the limit of 16"), std::string::npos) << r.error;
}

TEST(LightsJson, LongQuotedTextIsCutAndTheErrorIsOneLine) {
    // A 100 000-byte string token that never ends: nlohmann quotes the token, the message must stay short.
    const std::string text = R"({"version": 1, "description": ")" + std::string(100000, 'a') + "\n";
    breach::LightsFile file;
    const breach::ImportResult r = parseText(text, file);
    EXPECT_FALSE(r.ok);
    EXPECT_LT(r.error.size(), 400u) << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos);
    EXPECT_EQ(r.error.rfind("mem.json: json: parse error at line 2, column 0: syntax error while parsing value - "
                            "invalid string: control character U+000A (LF) must be escaped to \\u000A or \\n; last read: "
                            "'\"aaaa",
                            0),
              0u)
        << r.error;
    EXPECT_EQ(r.error.substr(r.error.size() - 3), "...");
}

TEST(LightsJson, MissingFileDirectoryAndFifoAreRefusedWithoutBlocking) {
    breach::LightsFile file;
    EXPECT_EQ(breach::parseLightsFile("/nonexistent/lights.json", file).error,
              "/nonexistent/lights.json: file: cannot open: No such file or directory");
    EXPECT_EQ(breach::parseLightsFile(kLightsCorpus, file).error, kLightsCorpus + ": file: not a regular file");
    if (!breach::test::kHaveFifos) GTEST_SKIP() << "no FIFOs on this system (the missing file and folder were checked)";
    const std::string dir = breach::test::makeTempFolder("breach-lights-fifo");
    ASSERT_FALSE(dir.empty());
    const std::string fifo = std::string(dir) + "/lights.json";
    ASSERT_TRUE(breach::test::makeFifo(fifo));
    EXPECT_EQ(breach::parseLightsFile(fifo, file).error, fifo + ": file: not a regular file");
    std::filesystem::remove_all(dir);
}

TEST(LightsJson, TruncatedInputsNeverCrash) {
    std::ifstream in(kLightsCorpus + "valid_every_key.json", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t n = 0; n + 1 < bytes.size(); ++n) { // every prefix but the whole file (and its final newline)
        breach::LightsFile file;
        const breach::ImportResult r = parseText(bytes.substr(0, n), file);
        EXPECT_FALSE(r.ok) << n;
        EXPECT_EQ(r.error.find('\n'), std::string::npos);
    }
}

// applyLights --------------------------------------------------------------------------------------------------------

breach::Light make(breach::LightType type, const char* name) {
    breach::Light l;
    l.type = type;
    l.name = name;
    return l;
}

breach::Scene sceneWithLights() {
    breach::Scene s;
    s.lights = {make(breach::LightType::Point, "p0"), make(breach::LightType::Directional, "d0"),
                make(breach::LightType::Spot, "s0"), make(breach::LightType::Directional, "d1")};
    return s;
}

std::vector<std::string> names(const breach::Scene& s) {
    std::vector<std::string> n;
    for (const breach::Light& l : s.lights) n.push_back(l.name);
    return n;
}

TEST(ApplyLights, AddsAfterTheScenesLights) {
    breach::LightsFile file;
    file.lights = {make(breach::LightType::Point, "f0"), make(breach::LightType::Spot, "f1")};
    breach::Scene s = sceneWithLights();
    ASSERT_TRUE(breach::applyLights(file, s).ok);
    EXPECT_EQ(names(s), (std::vector<std::string>{"p0", "d0", "s0", "d1", "f0", "f1"}));
}

TEST(ApplyLights, ReplaceRemovesPointAndSpotLightsOnly) {
    breach::LightsFile file;
    file.replace = true;
    file.lights = {make(breach::LightType::Point, "f0")};
    breach::Scene s = sceneWithLights();
    ASSERT_TRUE(breach::applyLights(file, s).ok);
    EXPECT_EQ(names(s), (std::vector<std::string>{"d0", "d1", "f0"}));
}

TEST(ApplyLights, SunReplacesEveryDirectionalLightAndComesFirst) {
    breach::LightsFile file;
    file.sun = make(breach::LightType::Directional, "sun");
    breach::Scene s = sceneWithLights();
    ASSERT_TRUE(breach::applyLights(file, s).ok);
    EXPECT_EQ(names(s), (std::vector<std::string>{"sun", "p0", "s0"}));
    // Sun and replace: the file's lights are all there is.
    file.replace = true;
    file.lights = {make(breach::LightType::Spot, "f0")};
    s = sceneWithLights();
    ASSERT_TRUE(breach::applyLights(file, s).ok);
    EXPECT_EQ(names(s), (std::vector<std::string>{"sun", "f0"}));
}

TEST(ApplyLights, TheSceneMayNotExceedTheLimitAndStaysAsItWas) {
    breach::LightsFile file;
    file.source = "f.json";
    file.lights.assign(3, make(breach::LightType::Point, "f"));
    breach::LightsLimits limits;
    limits.maxLights = 4;
    breach::Scene s = sceneWithLights(); // 2 point/spot + 3 = 5 > 4
    EXPECT_EQ(breach::applyLights(file, s, limits).error,
              "f.json: lights: the scene would have 5 point and spot lights, over the limit of 4");
    EXPECT_EQ(names(s), (std::vector<std::string>{"p0", "d0", "s0", "d1"}));
    file.replace = true; // 0 + 3 fits
    EXPECT_TRUE(breach::applyLights(file, s, limits).ok);
    EXPECT_EQ(s.lights.size(), 5u);
}

// The example files of assets/lights/ -----------------------------------------------------------------------------------

size_t count(const breach::LightsFile& f, breach::LightType type) {
    size_t n = 0;
    for (const breach::Light& l : f.lights) n += l.type == type;
    return n;
}

TEST(LightsAssets, DabrovicSponzaHas20PointLightsWithFiniteRangesInsideTheBuilding) {
    const breach::LightsFile f = parse(kAssets + "dabrovic-sponza.json");
    // Dusk: a dim sun replaces the default one (and the ambient follows it), so the lamps show.
    ASSERT_TRUE(f.sun);
    EXPECT_FLOAT_EQ(f.sun->intensity, 0.6f);
    EXPECT_FALSE(f.replace);
    ASSERT_EQ(f.lights.size(), 20u);
    EXPECT_EQ(count(f, breach::LightType::Point), 20u);
    std::set<std::string> unique;
    for (const breach::Light& l : f.lights) {
        SCOPED_TRACE(l.name);
        unique.insert(l.name);
        EXPECT_GT(l.range, 0.0f);
        // The four atrium lamps cast shadows (24 cube faces), the arcade and gallery lamps do not.
        EXPECT_EQ(l.castShadows, l.name.rfind("atrium[", 0) == 0);
        // Inside the walls (x -16.2..16.2, z -7.22..7.22) and under the upper gallery's ceiling (10.09).
        EXPECT_LT(std::fabs(l.position.x), 16.2);
        EXPECT_LT(std::fabs(l.position.z), 7.22);
        EXPECT_GT(l.position.y, 0.09);
        EXPECT_LT(l.position.y, 10.09);
    }
    EXPECT_EQ(unique.size(), 20u);
}

TEST(LightsAssets, MilkTruckHasOneShadowCastingSpot) {
    const breach::LightsFile f = parse(kAssets + "cesium-milk-truck.json");
    ASSERT_EQ(f.lights.size(), 1u);
    EXPECT_EQ(count(f, breach::LightType::Spot), 1u);
    EXPECT_TRUE(f.lights[0].castShadows);
    // It points at the truck (bounds x -2.43..2.44, y -0.07..2.58, z -1.4..1.4): the axis passes near its middle.
    const glm::dvec3 toMiddle = glm::dvec3(0, 1.25, 0) - f.lights[0].position;
    const double cosAngle = glm::dot(glm::normalize(toMiddle), glm::dvec3(f.lights[0].direction));
    EXPECT_GT(cosAngle, std::cos(double(f.lights[0].innerCone)));
}

TEST(LightsAssets, ShadowBoxHasTheSunAndOneSpotBothCastingShadows) {
    const breach::LightsFile f = parse(kAssets + "shadow-box.json");
    ASSERT_TRUE(f.sun);
    EXPECT_TRUE(f.sun->castShadows);
    EXPECT_TRUE(f.replace);
    ASSERT_EQ(f.lights.size(), 1u);
    EXPECT_EQ(f.lights[0].type, breach::LightType::Spot);
    EXPECT_TRUE(f.lights[0].castShadows);
    // The sun comes down at 41.7 degrees, so the 12 m pillar's shadow is 13.5 m long (docs/lights.md).
    const glm::dvec3 d = glm::normalize(glm::dvec3(f.sun->direction));
    EXPECT_NEAR(glm::degrees(std::asin(-d.y)), 41.67, 0.01);
    EXPECT_NEAR(12.0 * std::sqrt(1.0 - d.y * d.y) / -d.y, 13.48, 0.01);
}

TEST(LightsAssets, ShadowTestHasTheSunAndOneSpotBothCastingShadows) {
    const breach::LightsFile f = parse(kAssets + "shadow-test.json");
    ASSERT_TRUE(f.sun);
    EXPECT_TRUE(f.sun->castShadows);
    EXPECT_TRUE(f.replace);
    ASSERT_EQ(f.lights.size(), 1u);
    EXPECT_EQ(count(f, breach::LightType::Spot), 1u);
    EXPECT_TRUE(f.lights[0].castShadows);
    // On the scene it is written for, the result is exactly the sun and the spot.
    breach::SyntheticParams p;
    p.objects = 64;
    p.meshes = 5;
    p.lights = 3;
    breach::Scene s = breach::makeSyntheticScene(p);
    ASSERT_EQ(s.lights.size(), 4u);
    ASSERT_TRUE(breach::applyLights(f, s).ok);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, breach::LightType::Directional);
    EXPECT_EQ(s.lights[1].type, breach::LightType::Spot);
}

TEST(LightsAssets, EveryFileInTheFolderParses) {
    ASSERT_TRUE(std::filesystem::is_directory(kAssets));
    size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(kAssets)) {
        const std::string name = e.path().filename().string();
        if (name.size() < 5 || name.substr(name.size() - 5) != ".json") continue;
        SCOPED_TRACE(name);
        parse(kAssets + name);
        ++n;
    }
    EXPECT_EQ(n, 4u);
}

} // namespace
