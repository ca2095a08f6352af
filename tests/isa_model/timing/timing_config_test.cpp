// TimingConfig: JSON round trip, the shipped default file, rejection of unknown keys, wrong
// types and impossible values, and the parameter table against the README.
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bvhsim/timing/timing_config.h"

namespace bvhsim::timing {
namespace {

using json = nlohmann::json;

std::string read_file(const std::string& relative) {
    std::ifstream in(std::string(BVHSIM_SOURCE_DIR) + "/" + relative);
    EXPECT_TRUE(in.good()) << relative;
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The message of the std::invalid_argument that from_json throws, or "" when it does not.
std::string rejection(const json& config) {
    try {
        TimingConfig::from_json(config);
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return "";
}

TEST(TimingConfig, DefaultsRoundTrip) {
    const TimingConfig defaults;
    EXPECT_EQ(TimingConfig::from_json(defaults.to_json()), defaults);
    EXPECT_EQ(TimingConfig::from_json(json::object()), defaults);
    TimingConfig changed;
    changed.compute_units = 8;
    changed.infinity_cache_enabled = false;
    changed.wave_distribution = WaveDistribution::kBlocked;
    changed.dram_bandwidth_gb_per_s = 0.0;
    EXPECT_EQ(TimingConfig::from_json(changed.to_json()), changed);
}

TEST(TimingConfig, ShippedDefaultFileHoldsEveryKeyAtItsDefault) {
    const json file = json::parse(read_file("isa_model/timing/rdna2_default.json"));
    EXPECT_EQ(file, TimingConfig{}.to_json());
    EXPECT_EQ(TimingConfig::from_json(file), TimingConfig{});
}

// The README's table of defaults states each default once more: it must be the code's (the
// default configuration is declared once, in timing_config.h; rdna2_default.json is checked
// above).
TEST(TimingConfig, ReadmeDefaultsTableIsTheCodesDefaults) {
    const std::string readme = read_file("isa_model/timing/README.md");
    const size_t table = readme.find("| key | default | unit | meaning and source |");
    ASSERT_NE(table, std::string::npos);
    const json defaults = TimingConfig{}.to_json();
    const std::regex row(R"(^\| `([a-z_0-9.]+)` \| `?([^|`]+?)`? \|)");
    std::istringstream lines(readme.substr(table));
    std::string line;
    std::getline(lines, line);  // the header
    std::getline(lines, line);  // the rule
    size_t rows = 0;
    while (std::getline(lines, line) && line.rfind("| ", 0) == 0) {
        std::smatch m;
        ASSERT_TRUE(std::regex_search(line, m, row)) << line;
        std::string key = m[1].str();
        for (char& c : key) c = c == '.' ? '/' : c;
        const json::json_pointer at("/" + key);
        ASSERT_TRUE(defaults.contains(at)) << m[1].str() << " is no configuration key";
        const json& value = defaults.at(at);
        const std::string stated = m[2].str();
        if (value.is_number_float())
            EXPECT_EQ(std::stod(stated), value.get<double>()) << m[1].str();
        else
            EXPECT_EQ(stated, value.dump()) << m[1].str();
        ++rows;
    }
    EXPECT_EQ(rows, timing_parameters().size());  // every key has its row
}

TEST(TimingConfig, PartialConfigKeepsOtherDefaults) {
    const TimingConfig config = TimingConfig::from_json(json::parse(R"({"gpu": {"compute_units": 8},
                                                "memory": {"l0": {"latency": 70}}})"));
    EXPECT_EQ(config.compute_units, 8u);
    EXPECT_EQ(config.l0.latency_cycles, 70u);
    EXPECT_EQ(config.l0.size_bytes, TimingConfig{}.l0.size_bytes);
    EXPECT_EQ(config.l2, TimingConfig{}.l2);
}

TEST(TimingConfig, UnknownKeysAreNamed) {
    EXPECT_NE(rejection(json::parse(R"({"memory": {"l0": {"sise_bytes": 1}}})"))
                  .find("unknown key 'memory.l0.sise_bytes'"),
              std::string::npos);
    EXPECT_NE(rejection(json::parse(R"({"gpus": {}})")).find("'gpus'"), std::string::npos);
    EXPECT_NE(rejection(json::parse(R"({"gpu": {"compute_units": 4, "cu": 1}})")).find("'gpu.cu'"),
              std::string::npos);
}

TEST(TimingConfig, WrongTypesAreRejected) {
    for (const char* text :
         {R"({"gpu": {"compute_units": "72"}})", R"({"gpu": {"compute_units": -1}})",
          R"({"gpu": {"compute_units": 1.5}})", R"({"gpu": {"compute_units": true}})",
          R"({"gpu": {"clock_ghz": "fast"}})", R"({"memory": 5})",
          R"({"memory": {"infinity_cache": {"enabled": 1}}})",
          R"({"gpu": {"wave_distribution": "random"}})", R"({"gpu": {"compute_units": {}}})",
          R"([1, 2])"}) {
        EXPECT_NE(rejection(json::parse(text)), "") << text;
    }
    EXPECT_NE(
        rejection(json::parse(R"({"gpu": {"compute_units": "72"}})")).find("gpu.compute_units"),
        std::string::npos);
}

TEST(TimingConfig, ImpossibleValuesAreRejected) {
    for (const char* text : {
             R"({"gpu": {"compute_units": 0}})",
             R"({"gpu": {"waves_per_cu": 0}})",
             R"({"gpu": {"simds_per_cu": 0}})",
             R"({"gpu": {"cus_per_shader_array": 0}})",
             R"({"gpu": {"clock_ghz": 0}})",
             R"({"gpu": {"clock_ghz": -2.25}})",
             R"({"memory": {"line_bytes": 64}})",
             R"({"memory": {"l0_lines_per_cycle": 0}})",
             R"({"memory": {"l0": {"size_bytes": 24576}}})",  // 48 sets
             R"({"memory": {"l1": {"ways": 0}}})",
             R"({"memory": {"l2": {"ways": 3}}})",  // 4 MiB / 384 B: not whole sets
             R"({"memory": {"l2": {"size_bytes": 100}}})",
             R"({"memory": {"dram": {"bandwidth_gb_per_s": -1}}})",
             R"({"ray_accelerator": {"box_latency": 0}})",
             R"({"ray_accelerator": {"triangle_latency": 0}})",
             R"({"shader": {"alu_cycles_per_iteration": 100000000}})",
         }) {
        EXPECT_NE(rejection(json::parse(text)), "") << text;
    }
    // The Infinity Cache's geometry only matters when it is enabled.
    EXPECT_EQ(rejection(json::parse(R"({"memory": {"infinity_cache": {"enabled": false,
                                                                       "ways": 3}}})")),
              "");
    TimingConfig config;
    config.l0.ways = 3;
    EXPECT_THROW(config.validate(), std::invalid_argument);
}

TEST(TimingConfig, EveryParameterIsDocumentedInTheReadme) {
    const std::string readme = read_file("isa_model/timing/README.md");
    const auto parameters = timing_parameters();
    EXPECT_EQ(parameters.size(), TimingConfig{}.to_json().flatten().size());
    for (const ParameterInfo& parameter : parameters) {
        EXPECT_NE(readme.find("`" + parameter.key + "`"), std::string::npos) << parameter.key;
        EXPECT_FALSE(parameter.doc.empty()) << parameter.key;
    }
}

}  // namespace
}  // namespace bvhsim::timing
