// `hnav demo` end to end without real data: the page exists, every embedded picture decodes, every file it
// names exists, and each section's numbers are finite and in their ranges.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "hnav/core/image.hpp"
#include "test_support.hpp"

namespace hnav::testing {
namespace {

// Strict RFC 4648 base64 with padding; nullopt for any other character or a bad length.
std::optional<std::string> base64Decode(const std::string& text) {
  if (text.size() % 4 != 0) return std::nullopt;
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const int pad = (text[i + 3] == '=') + (text[i + 2] == '=');
    if (pad > 0 && i + 4 != text.size()) return std::nullopt;
    int v[4];
    for (int k = 0; k < 4; ++k) {
      v[k] = k >= 4 - pad ? 0 : value(text[i + k]);
      if (v[k] < 0) return std::nullopt;
    }
    const unsigned n = (unsigned(v[0]) << 18) | (unsigned(v[1]) << 12) | (unsigned(v[2]) << 6) | unsigned(v[3]);
    out.push_back(static_cast<char>(n >> 16));
    if (pad < 2) out.push_back(static_cast<char>((n >> 8) & 0xff));
    if (pad < 1) out.push_back(static_cast<char>(n & 0xff));
  }
  return out;
}

// Every number in a JSON document is finite (NaN and ±inf are written as null, so null counts as not finite).
void expectFinite(const nlohmann::json& j, const std::string& where) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) expectFinite(value, where + "/" + key);
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) expectFinite(j[k], where + "/" + std::to_string(k));
  } else if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  } else {
    EXPECT_FALSE(j.is_null()) << where;
  }
}

// The values of attribute `name` of every tag that starts with `tag` ("<img", "src"), in page order. The page
// holds megabytes of data URIs, so this scans with find rather than a backtracking regex.
std::vector<std::string> attributes(const std::string& html, const std::string& tag, const std::string& name) {
  std::vector<std::string> out;
  const std::string key = " " + name + "=\"";
  for (std::size_t p = html.find(tag); p != std::string::npos; p = html.find(tag, p + 1)) {
    const std::size_t close = html.find('>', p);
    const std::size_t at = html.find(key, p);
    if (at == std::string::npos || at > close) continue;
    const std::size_t begin = at + key.size(), end = html.find('"', begin);
    if (end == std::string::npos) break;
    out.push_back(html.substr(begin, end - begin));
  }
  return out;
}

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// The page: one section per id, every <img> a data URI whose bytes decode as the type it says, every link an
// anchor that exists or a file beside the page.
void checkPage(const std::filesystem::path& out, const nlohmann::json& sections) {
  const std::string html = slurp(out / "index.html");
  ASSERT_FALSE(html.empty());
  for (const auto& id : sections) {
    EXPECT_NE(html.find("id=\"" + id.get<std::string>() + "\""), std::string::npos) << id;
  }
  int pngs = 0, svgs = 0;
  for (const std::string& src : attributes(html, "<img", "src")) {
    const std::string png = "data:image/png;base64,", svg = "data:image/svg+xml;base64,";
    if (src.rfind(png, 0) == 0) {
      const auto bytes = base64Decode(src.substr(png.size()));
      ASSERT_TRUE(bytes) << "bad base64 in PNG " << pngs;
      const Image8 image = decodePng(*bytes, "figure");
      EXPECT_GT(image.width, 50);
      EXPECT_GT(image.height, 50);
      ++pngs;
    } else if (src.rfind(svg, 0) == 0) {
      const auto bytes = base64Decode(src.substr(svg.size()));
      ASSERT_TRUE(bytes) << "bad base64 in SVG " << svgs;
      EXPECT_NE(bytes->find("<svg"), std::string::npos);
      EXPECT_NE(bytes->find("</svg>"), std::string::npos);
      ++svgs;
    } else {
      EXPECT_TRUE(std::filesystem::exists(out / src)) << src;  // a file beside the page
    }
  }
  EXPECT_GE(pngs, 6);
  EXPECT_GE(svgs, 2);
  // Links are in-page anchors (to a section that exists) or files beside the page.
  for (const std::string& target : attributes(html, "<a", "href")) {
    if (target.rfind("#", 0) == 0) {
      EXPECT_NE(html.find("id=\"" + target.substr(1) + "\""), std::string::npos) << target;
    } else if (target.rfind("http", 0) != 0) {
      EXPECT_TRUE(std::filesystem::exists(out / target)) << target;
    }
  }
}

// The page's sections: core and one per module that is built, in page order.
nlohmann::json expectedSections() {
  nlohmann::json s = {"core"};
#ifdef HNAV_HAVE_TSP
  s.push_back("tsp");
#endif
#ifdef HNAV_HAVE_EXPLORE
  s.push_back("explore");
#endif
#ifdef HNAV_HAVE_FEATURES
  s.push_back("features");
#endif
#ifdef HNAV_HAVE_SLAM
  s.push_back("slam");
#endif
#ifdef HNAV_HAVE_SCENE
  s.push_back("scene");
#endif
#ifdef HNAV_HAVE_NBV
  s.push_back("nbv");
#endif
#ifdef HNAV_HAVE_COVERAGE
  s.push_back("coverage");
#endif
#ifdef HNAV_HAVE_DIRECTIONS
  s.push_back("directions");
#endif
  return s;
}

void checkExplore(const nlohmann::json& ex) {
  EXPECT_GT(ex["mean_greedy_m"].get<double>(), 10.0);
  EXPECT_GT(ex["mean_tsp_m"].get<double>(), 10.0);
  EXPECT_GE(ex["explored_fraction_min"].get<double>(), 0.9);
  EXPECT_LE(ex["explored_fraction_min"].get<double>(), 1.0);
  EXPECT_EQ(ex["failures"], 0);
  EXPECT_GE(ex["p_value"].get<double>(), 0.0);
  EXPECT_LE(ex["p_value"].get<double>(), 1.0);
}

void checkDirections(const nlohmann::json& d) {
  const nlohmann::json& grid = d["grid"];
  EXPECT_GT(grid["route_m"].get<double>(), 500.0);
  EXPECT_GE(grid["decision_points"].get<int>(), 2);
  EXPECT_GT(grid["actions"].get<int>(), 0);
  for (const char* style : {"turn_by_turn", "landmark", "street"}) EXPECT_GE(grid["instructions"][style].get<int>(), 1);
  EXPECT_GT(d["reward_recovery_ratio"].get<double>(), 0.5);
  EXPECT_LT(d["reward_recovery_ratio"].get<double>(), 1.5);
  EXPECT_FALSE(d.contains("monaco"));  // no data: no Monaco part
}

void checkCore(const nlohmann::json& core) {
  EXPECT_GT(core["rooms"].get<int>(), 1);
  EXPECT_GE(core["doors"].get<int>() + 1, core["rooms"].get<int>());  // the rooms are connected
  EXPECT_GT(core["straight_line_m"].get<double>(), 0.0);
  EXPECT_GE(core["path_m"].get<double>(), core["straight_line_m"].get<double>());
  EXPECT_EQ(core["intel"], "skipped");
}

void checkTsp(const nlohmann::json& tsp) {
  for (const char* instance : {"random", "rooms"}) {
    const nlohmann::json& t = tsp[instance];
    EXPECT_GT(t["n"].get<int>(), 2) << instance;
    EXPECT_LE(t["lower_bound"].get<double>(), t["length"].get<double>() + 1e-6) << instance;
    EXPECT_LE(t["length"].get<double>(), t["lk_length"].get<double>() + 1e-6) << instance;
    if (t["optimal"].get<bool>()) {
      EXPECT_NEAR(t["lower_bound"].get<double>(), t["length"].get<double>(), 1e-6) << instance;
    }
  }
}

void checkFeatures(const nlohmann::json& f) {
  for (const auto& [name, ms] : f["ms_per_100"].items()) EXPECT_GT(ms.get<double>(), 0.0) << name;
  for (const auto& [transform, descriptors] : f["synthetic"].items()) {
    for (const auto& [name, d] : descriptors.items()) {
      for (const char* key : {"final_precision", "final_recall", "recall_at_p95"}) {
        EXPECT_GE(d[key].get<double>(), 0.0) << transform << " " << name << " " << key;
        EXPECT_LE(d[key].get<double>(), 1.0) << transform << " " << name << " " << key;
      }
    }
  }
  EXPECT_GT(f["synthetic"]["translate:10"]["ours"]["final_precision"].get<double>(), 0.9);
}

void checkSlam(const nlohmann::json& slam) {
  const nlohmann::json& g = slam["generated"];
  EXPECT_EQ(g["pairs"], 200);
  EXPECT_GT(g["ate_rmse_m"].get<double>(), 0.01);  // the heading drift leaves an error the alignment cannot remove
  EXPECT_LT(g["ate_rmse_m"].get<double>(), 0.5);
  EXPECT_GT(g["rpe_per_frame_m"].get<double>(), 0.0);
  EXPECT_FALSE(slam.contains("fr3_tracking"));  // no data: no real part
#ifdef HNAV_HAVE_SCENE
  // The synthetic loop walk: every frame tracked, loops found and none false, and closing them pulls the
  // trajectory onto the ground truth.
  const nlohmann::json& loop = slam["loop"];
  EXPECT_GE(loop["frames"].get<int>(), 150);
  EXPECT_EQ(loop["tracked"], loop["frames"]);
  EXPECT_GE(loop["loops_accepted"].get<int>(), 5);
  EXPECT_EQ(loop["false_loops"], 0);
  EXPECT_LT(loop["ate_m"].get<double>(), 0.02);
  EXPECT_LT(loop["ate_m"].get<double>(), loop["ate_odometry_m"].get<double>());
#else
  EXPECT_FALSE(slam.contains("loop"));
#endif
}

void checkScene(const nlohmann::json& scene) {
  const nlohmann::json& kitchen = scene["kitchen"];
  EXPECT_GE(kitchen["articulations"].get<int>(), 1);
  for (const char* state : {"closed", "open"}) {
    if (kitchen[state].contains("depth_within_1mm_of_ray_cast")) {  // GLES available: it agrees with the ray caster
      EXPECT_GT(kitchen[state]["depth_within_1mm_of_ray_cast"].get<double>(), 0.99) << state;
    }
  }
}

// Each section's key numbers lie in their ranges.
void checkNumbers(const nlohmann::json& n) {
  for (const auto& [section, numbers] : n.items()) {
    SCOPED_TRACE(section);
    if (section == "core") checkCore(numbers);
    if (section == "tsp") checkTsp(numbers);
    if (section == "explore") checkExplore(numbers);
    if (section == "features") checkFeatures(numbers);
    if (section == "slam") checkSlam(numbers);
    if (section == "scene") checkScene(numbers);
    if (section == "nbv") {
      EXPECT_GE(numbers["steps"].get<int>(), 1);
      EXPECT_GT(numbers["coverage_observable"].get<double>(), 0.0);
    }
    if (section == "coverage") {
      EXPECT_GE(numbers["poses"].get<int>(), 1);
      EXPECT_GT(numbers["observable_voxels"].get<int>(), 0);
      EXPECT_GE(numbers["coverage_observable"].get<double>(), 0.8);
      EXPECT_LE(numbers["coverage_observable"].get<double>(), 1.0);
    }
    if (section == "directions") checkDirections(numbers);
  }
}

TEST(DemoCli, WritesAPageWhosePicturesDecodeAndWhoseNumbersAreSane) {
  TempDir dir;
  std::filesystem::create_directories(dir / "no-data");
  const ScopedEnv data("HNAV_DATA_DIR", (dir / "no-data").string());
  const ScopedEnv models("HNAV_MODELS_DIR", (dir / "no-data").string());
  const auto out = dir / "demo";
  const CliResult r = runCli("demo --no-data --quiet --json --seed 2 --out '" + out.string() + "'", dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["sections"], expectedSections());
  EXPECT_EQ(summary["index"], (out / "index.html").string());
  expectFinite(summary["numbers"], "numbers");
  checkPage(out, summary["sections"]);
  checkNumbers(summary["numbers"]);
  // The raw outputs beside the page parse as JSON.
  for (const char* file : {"explore/bench.json", "directions/bench.json", "directions/grid/descriptions.json"}) {
    const std::string section = std::string(file).substr(0, std::string(file).find('/'));
    if (summary["numbers"].contains(section)) {
      EXPECT_TRUE(nlohmann::json::accept(slurp(out / file))) << file;
    }
  }
}

}  // namespace
}  // namespace hnav::testing
