// SPDX-License-Identifier: MIT
// The key table (lib/ladle/io/case_keys.cpp) drives the reader, case.resolved.toml and the key
// tables of docs/case-format.md: these tests hold the three together.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ladle/core/error.hpp"
#include "ladle/io/case_config.hpp"
#include "ladle/io/case_keys.hpp"

using namespace ladle;

namespace {

const std::string kDocs = std::string(LADLE_SOURCE_DIR) + "/docs/case-format.md";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The text between "<!-- keys:SECTION -->\n" and "<!-- /keys -->", or "(no block)".
std::string block_of(const std::string& doc, std::string_view section) {
  std::string open = "<!-- keys:" + std::string(section) + " -->\n";
  size_t a = doc.find(open);
  if (a == std::string::npos) return "(no block)";
  a += open.size();
  size_t b = doc.find("<!-- /keys -->", a);
  return b == std::string::npos ? "(unclosed block)" : doc.substr(a, b - a);
}

const char* kCase2D = R"(
[case]
dimension = 2
output = "out"
[mold]
file = "mold.stl"
slice_offset = 5
[particles]
dx = "1 mm"
[solver]
end_time = "0.5 s"
[[gate]]
centre = [0, -20, 5]
normal = [0, 1, 0]
width = 10
length = 10
velocity = 1
[[vent]]
min = [0, 0, 0]
max = [1, 1, 1]
[[fluid_block]]
min = [0, 0, 0]
max = [1, 1, 1]
)";

/// kCase2D with `key = value` in [section]: replacing the key's line, added after the section's
/// header, or in a new section.
std::string with_key(std::string_view section, std::string_view key, const std::string& value) {
  std::string text = kCase2D;
  std::string header = "\n[" + std::string(section) + "]\n";
  std::string line = std::string(key) + " = " + value + "\n";
  size_t at = text.find(header);
  if (at == std::string::npos) return text + header + line;
  at += header.size();
  size_t end = std::min(text.find("\n[", at), text.size());
  size_t old = text.find("\n" + std::string(key) + " = ", at - 1);
  if (old != std::string::npos && old < end) {
    size_t eol = text.find('\n', old + 1);
    return text.replace(old + 1, eol - old, line);
  }
  return text.insert(at, line);
}

std::string error_of(const std::string& text) {
  try {
    parse_case(text, "case.toml", "/base");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Whether `e` is "case.toml: <place> (line N): <problem>".
testing::AssertionResult is_error(const std::string& e, const std::string& place, const std::string& problem) {
  std::string head = "case.toml: " + place + " (line ", tail = "): " + problem;
  if (e.rfind(head, 0) == 0 && e.size() >= tail.size() && e.compare(e.size() - tail.size(), tail.size(), tail) == 0)
    return testing::AssertionSuccess();
  return testing::AssertionFailure() << "got '" << e << "', want '" << head << "N" << tail << "'";
}

}  // namespace

TEST(CaseKeys, DocsTablesMatchTheKeyTable) {
  const std::string doc = slurp(kDocs);
  ASSERT_FALSE(doc.empty()) << kDocs;
  const std::string want = with_case_key_tables(doc);
  if (const char* w = std::getenv("LADLE_WRITE_DOCS"); w && std::string(w) == "1" && want != doc) {
    std::ofstream(kDocs, std::ios::binary) << want;
    GTEST_SKIP() << "rewrote " << kDocs;
  }
  for (std::string_view section : case_key_sections())
    EXPECT_EQ(block_of(doc, section), case_keys_markdown(section))
        << "docs/case-format.md, keys of [" << section << "]: put this between <!-- keys:" << section
        << " --> and <!-- /keys -->, or run this test with LADLE_WRITE_DOCS=1:\n"
        << case_keys_markdown(section);
  EXPECT_EQ(doc, want) << "docs/case-format.md differs from its key tables; run this test with LADLE_WRITE_DOCS=1";
}

TEST(CaseKeys, DocsCheckCanFail) {
  std::string doc = "text\n<!-- keys:post -->\n| stale |\n<!-- /keys -->\nmore\n";
  std::string fixed = with_case_key_tables(doc);
  EXPECT_NE(fixed, doc);
  EXPECT_EQ(fixed, "text\n<!-- keys:post -->\n" + case_keys_markdown("post") + "<!-- /keys -->\nmore\n");
  EXPECT_EQ(with_case_key_tables(fixed), fixed);
  EXPECT_THROW(with_case_key_tables("<!-- keys:nonsense -->\n<!-- /keys -->"), std::runtime_error);
  EXPECT_THROW(with_case_key_tables("<!-- keys:post -->\n"), std::runtime_error);
}

TEST(CaseKeys, MarkdownRowPerKey) {
  std::string md = case_keys_markdown("solver");
  EXPECT_NE(md.find("| `cfl` | Courant number on h / (c + max speed), c the largest local sound speed c0 (rho/rho0)^3 of Eq. (11), at least c0 | — | (0, 1] | `0.2` |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `end_time` | simulated end time | time | > `start_time` | required |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `min_time_step` |"), std::string::npos);
  EXPECT_NE(md.find("`1e-9 s` |"), std::string::npos) << md;
  EXPECT_NE(case_keys_markdown("fluid").find("`[0, 0, -9.81] m/s2`"), std::string::npos);
  EXPECT_NE(case_keys_markdown("gate").find("| `shape` | `rectangle` or `circle` | — | `rectangle`, `circle` | `rectangle` |"),
            std::string::npos);
}

TEST(CaseKeys, SectionsAndKeysAreUnique) {
  std::vector<std::string_view> sections = case_key_sections();
  for (size_t i = 0; i < sections.size(); ++i)
    for (size_t j = i + 1; j < sections.size(); ++j)
      EXPECT_NE(sections[i], sections[j]) << "a section's keys must be contiguous";
  auto keys = case_keys();
  for (size_t i = 0; i < keys.size(); ++i) {
    EXPECT_FALSE(keys[i].meaning.empty()) << keys[i].name;
    // Unbound: the [[...]] tables' keys, and the tables of [thermal] (read by hand).
    EXPECT_EQ(keys[i].bound(), !is_array_section(keys[i].section) && keys[i].type != KeyType::Schedule)
        << keys[i].name;
    for (size_t j = i + 1; j < keys.size(); ++j)
      EXPECT_FALSE(keys[i].section == keys[j].section && keys[i].name == keys[j].name) << keys[i].name;
  }
  EXPECT_THROW(case_key("solver", "no_such_key"), std::logic_error);
}

TEST(CaseKeys, AbsentKeysTakeTheTableDefaults) {
  CaseConfig c = parse_case(kCase2D, "case.toml", "/base");
  const CaseConfig defaults;
  for (const auto& k : case_keys()) {
    if (!k.bound() || k.need != KeyNeed::Fixed) continue;
    EXPECT_EQ(k.toml(k.bind.get(c)), k.toml(*k.default_value(c))) << k.section << "." << k.name;
    EXPECT_EQ(k.toml(k.bind.get(c)), k.toml(k.bind.get(defaults))) << k.section << "." << k.name;
  }
  EXPECT_EQ(c.name, "case");
  EXPECT_DOUBLE_EQ(c.output_interval, 0.5 / 50);
  EXPECT_EQ(c.gates[0].name, "gate0");
  EXPECT_EQ(c.vents[0].name, "vent0");
  EXPECT_EQ(c.fluid_blocks[0].name, "block0");
}

TEST(CaseKeys, ResolvedCaseHasEveryKeyAndReadsBackTheSame) {
  CaseConfig c = parse_case(with_key("solver", "tension_limit", "\"none\""), "case.toml", "/base");
  std::string r = resolved_case_toml(c);
  for (const auto& k : case_keys()) {
    if (!k.bound()) continue;
    EXPECT_NE(r.find("\n" + std::string(k.name) + " = "), std::string::npos) << k.name << "\n" << r;
  }
  EXPECT_EQ(resolved_case_toml(parse_case(r, "resolved.toml", "/")), r);
}

TEST(CaseKeys, RangesRefuseWithTheTableMessage) {
  int checked = 0;
  for (const auto& k : case_keys()) {
    if (!k.bound() || !k.range || k.only_2d) continue;
    // Just outside the range, below it where it has a lower end.
    Real bad = std::isfinite(k.range->lo) ? k.range->lo - (k.range->lo_open ? 0.0 : 1.0) : k.range->hi + 1.0;
    std::string value = k.type == KeyType::Integer ? std::to_string(static_cast<long>(bad)) : std::to_string(bad);
    if (k.unit_required) value = "\"" + value + " " + si_unit(k.quantity) + "\"";
    std::string place = std::string(k.section) + "." + std::string(k.name);
    EXPECT_TRUE(is_error(error_of(with_key(k.section, k.name, value)), place, k.range->error())) << value;
    ++checked;
  }
  EXPECT_GE(checked, 15);
  EXPECT_TRUE(is_error(error_of(with_key("solver", "cfl", "1.5")), "solver.cfl", "must lie in (0, 1]"));
  EXPECT_TRUE(is_error(error_of(with_key("particles", "h_ratio", "3.5")), "particles.h_ratio", "must lie in [1, 3]"));
}

TEST(CaseKeys, ChoicesListTheirWords) {
  EXPECT_TRUE(is_error(error_of(with_key("particles", "kernel", "\"gauss\"")), "particles.kernel",
                       "'gauss' is not one of 'cubic_spline', 'wendland_c2'"));
  EXPECT_TRUE(is_error(error_of(with_key("wall", "ghost_pressure", "\"up\"")), "wall.ghost_pressure",
                       "'up' is not one of 'hydrostatic', 'mirror'"));
  EXPECT_TRUE(is_error(error_of(with_key("solver", "periodic", "\"w\"")), "solver.periodic",
                       "'w' must be 'none', 'x', 'y' or 'z'"));
  EXPECT_TRUE(is_error(error_of(with_key("mold", "slice_normal", "\"w\"")), "mold.slice_normal",
                       "'w' must be 'x', 'y' or 'z'"));
  EXPECT_TRUE(is_error(error_of(with_key("mold", "units", "\"yd\"")), "mold.units",
                       "unknown length unit 'yd' (m, cm, mm, um, in)"));
}
