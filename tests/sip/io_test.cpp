// Files of the CLI (sip/io.hpp): the solution round trip (bit-exact control points and T), the
// reader's errors naming the file and field, and the content of certificate.json, models.json and
// trajectory.csv against the objects they were written from; docs/certificate-format.md's table of
// entry kinds against the traits table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"
#include "util/hash.hpp"

namespace sipline::sip {
namespace {

using nlohmann::json;
using test::dataProblem;
using ::testing::HasSubstr;

std::string tempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "sip_io_" + name;
  std::filesystem::create_directories(dir);
  return dir;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

PlanResult fakeResult(const Eigen::VectorXd& x) {
  PlanResult r;
  r.status = PlanStatus::converged_certified;
  r.x = x;
  r.objective = 12.5;
  r.worst = {"torque[joint2] <= hi (Bernstein 3) on interval 1"};
  return r;
}

TEST(Io, SolutionRoundTripIsBitExact) {
  const Problem p = dataProblem("planar_reach.yaml");
  const Eigen::VectorXd x = test::wobbleMotion(p, 0.7, 1.234567890123, 13u);
  const std::string path = tempDir("roundtrip") + "/solution.json";
  PlanOptions o = p.spec().plan;
  writeSolution(path, p, fakeResult(x), o);
  const SolutionFile s = readSolution(path);
  EXPECT_EQ(s.problem_hash, p.hash());
  EXPECT_TRUE(std::filesystem::path(s.problem_path).is_absolute());
  EXPECT_TRUE(std::filesystem::equivalent(s.problem_path, test::dataPath("planar_reach.yaml")));
  EXPECT_EQ(s.control_points, p.controlPoints(x));  // exact: JSON keeps every bit of a double
  EXPECT_EQ(s.duration, p.duration(x));
  EXPECT_EQ(p.decisionVector(s.control_points, s.duration), x);
  EXPECT_EQ(s.status, "converged_certified");
  EXPECT_EQ(s.objective, 12.5);
  EXPECT_EQ(s.taylor_order, o.taylor_order);
  EXPECT_EQ(s.method, "taylor");
  EXPECT_EQ(s.tighten_by_remainder, o.tighten_by_remainder);
  const json j = json::parse(slurp(path));
  EXPECT_EQ(j["joints"], json({"joint1", "joint2"}));
  EXPECT_EQ(j["worst_constraints"].size(), 1u);
}

// The reader's error for a solution file with `text`.
std::string readError(const std::string& name, const std::string& text) {
  const std::string path = tempDir("errors") + "/" + name;
  std::ofstream(path) << text;
  try {
    readSolution(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Io, ReadSolutionErrorsNameTheFileAndField) {
  EXPECT_THAT(
      [] {
        try {
          readSolution("/nonexistent/solution.json");
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
        return std::string("(no error)");
      }(),
      HasSubstr("/nonexistent/solution.json: cannot open"));
  const std::string good_problem =
      R"("problem": {"file": "/p.yaml", "hash": "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef"})";
  EXPECT_THAT(readError("malformed.json", "{\"format\": \"sipline-solution/1\", "),
              HasSubstr("malformed.json: malformed JSON"));
  EXPECT_THAT(readError("format.json", "{\"format\": \"other/2\"}"), HasSubstr("'format'"));
  EXPECT_THAT(readError("noformat.json", "{}"), HasSubstr("missing field 'format'"));
  EXPECT_THAT(readError("nohash.json",
                        R"({"format": "sipline-solution/1", "problem": {"file": "/p.yaml"}})"),
              HasSubstr("missing field 'problem.hash'"));
  EXPECT_THAT(readError("nocp.json", "{\"format\": \"sipline-solution/1\", " + good_problem + "}"),
              HasSubstr("missing field 'control_points'"));
  EXPECT_THAT(readError("ragged.json", "{\"format\": \"sipline-solution/1\", " + good_problem +
                                           ", \"control_points\": [[1, 2], [3]], \"duration\": 1}"),
              HasSubstr("rows differ in length"));
  EXPECT_THAT(readError("string.json", "{\"format\": \"sipline-solution/1\", " + good_problem +
                                           ", \"control_points\": [[1, \"x\"]], \"duration\": 1}"),
              HasSubstr("non-number"));
  EXPECT_THAT(readError("flat.json", "{\"format\": \"sipline-solution/1\", " + good_problem +
                                         ", \"control_points\": [1, 2], \"duration\": 1}"),
              HasSubstr("list of rows"));
  EXPECT_THAT(readError("duration.json", "{\"format\": \"sipline-solution/1\", " + good_problem +
                                             ", \"control_points\": [[1]], \"duration\": -1}"),
              HasSubstr("field 'duration' -1 s outside [1e-06, 1e+06]"));
  EXPECT_THAT(readError("tiny.json", "{\"format\": \"sipline-solution/1\", " + good_problem +
                                         ", \"control_points\": [[1]], \"duration\": 1e-300}"),
              AllOf(HasSubstr("tiny.json"), HasSubstr("field 'duration'")));
  EXPECT_THAT(readError("overflow.json", "{\"format\": \"sipline-solution/1\", " + good_problem +
                                             ", \"control_points\": [[1e400]], \"duration\": 1}"),
              AllOf(HasSubstr("overflow.json"), HasSubstr("1e400")));
  EXPECT_THAT(readError("durtype.json", "{\"format\": \"sipline-solution/1\", " + good_problem +
                                            ", \"control_points\": [[1]], \"duration\": \"long\"}"),
              HasSubstr("durtype.json"));
  EXPECT_THAT(
      readError("hashtype.json",
                R"({"format": "sipline-solution/1", "problem": {"file": "/p.yaml", "hash": 7}})"),
      HasSubstr("hashtype.json"));
}

TEST(Io, CertificateFileHoldsEveryEntry) {
  // The swing pushed too fast: some checks violated (with witnesses), some proven.
  const Problem p = dataProblem("planar_reach.yaml");
  const Eigen::VectorXd x = test::bumpMotion(p, {{"joint1", 1.5}, {"joint2", -1.0}}, 0.7);
  const Certificate c = certify(p, x, test::certifyOn(p, 1));
  ASSERT_GT(c.violated, 0);
  ASSERT_GT(c.proven, 0);
  const std::string path = tempDir("certificate") + "/certificate.json";
  writeCertificate(path, p, c);
  const json j = json::parse(slurp(path));
  EXPECT_EQ(j["format"], "sipline-certificate/1");
  EXPECT_EQ(j["problem_hash"], p.hash());
  EXPECT_EQ(j["summary"]["proven"], c.proven);
  EXPECT_EQ(j["summary"]["violated"], c.violated);
  EXPECT_EQ(j["summary"]["undecided"], c.undecided);
  EXPECT_EQ(j["summary"]["all_proven"], false);
  ASSERT_EQ(j["entries"].size(), c.entries.size());
  for (std::size_t k = 0; k < c.entries.size(); ++k) {
    const auto& e = c.entries[k];
    const json& je = j["entries"][k];
    SCOPED_TRACE(e.constraint);
    EXPECT_EQ(je["constraint"], e.constraint);
    EXPECT_EQ(je["status"], toString(e.status));
    EXPECT_EQ(je["interval"], e.interval);
    EXPECT_EQ(je["enclosure"][0].get<double>(), e.enclosure.lower());
    EXPECT_EQ(je["enclosure"][1].get<double>(), e.enclosure.upper());
    // Continuous rows and joint limits give a witness when violated (instants and the duration
    // are decided by their value).
    EXPECT_EQ(je.contains("witness"),
              e.status == Status::violated && (e.interval >= 0 || e.kind.ends_with("_limit")));
    if (je.contains("witness")) {
      EXPECT_EQ(je["witness"]["t"].get<double>(), e.witness_time);
    }
  }
  EXPECT_THAT(certificateSummary(c), HasSubstr(std::to_string(c.violated) + " violated"));
}

// docs/certificate-format.md's table of entry kinds has a row for every row type of the traits
// table (kRowTraits), its kind in the first cell and its unit leading the last one ("N m", or
// "N m (N for a prismatic joint)"): a new family cannot land without its line in the table.
TEST(Io, EveryRowKindIsDocumentedWithItsUnit) {
  const std::string path = SIPLINE_SIP_TEST_DOCS "/certificate-format.md";
  const std::string text = slurp(path);
  ASSERT_FALSE(text.empty()) << path;
  // The table rows "| kinds | entries | unit |" after the table's heading.
  const std::size_t from = text.find("| kind | entries | `unit` |");
  ASSERT_NE(from, std::string::npos) << path << ": the table of kinds";
  std::vector<std::pair<std::string, std::string>> kinds;  // (first cell, last cell)
  std::istringstream in(text.substr(from));
  for (std::string line; std::getline(in, line) && line.starts_with("|");) {
    const std::size_t first = line.find('|', 1);
    const std::size_t last = line.rfind('|', line.size() - 2);
    if (first == std::string::npos || last <= first) continue;
    auto trim = [](std::string c) {
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
      return c;
    };
    kinds.emplace_back(line.substr(1, first - 1),
                       trim(line.substr(last + 1, line.size() - last - 2)));
  }
  ASSERT_GT(kinds.size(), kNumRowTypes) << path;
  for (const RowTraits& t : kRowTraits) {
    SCOPED_TRACE(std::string(t.name));
    const std::string kind = "`" + std::string(t.name) + "`";
    const auto row = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) {
      return k.first.find(kind) != std::string::npos;
    });
    ASSERT_NE(row, kinds.end()) << path << ": no row of the table of kinds names " << kind;
    const std::string& unit = row->second;
    const std::string u(t.unit);
    EXPECT_TRUE(unit == u || unit.starts_with(u + " (") || unit.starts_with(u + " for "))
        << path << ": the row of " << kind << " gives the unit '" << unit << "', row.hpp '" << u
        << "'";
  }
}

// The digests are SHA-256 (a known answer), 64 hex digits; files of an older sipline (16-digit
// FNV-1a digests) are refused naming the file and the field, with what to do.
TEST(Io, DigestsAreSha256AndLegacyDigestsAreRefused) {
  EXPECT_EQ(detail::Sha256().add("abc").hex(),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(detail::Sha256().hex(),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const Problem p = dataProblem("planar_reach.yaml");
  EXPECT_EQ(p.hash().size(), 64u);
  const Eigen::VectorXd x = p.initialGuess();
  const std::string d = motionDigest(p, x);
  EXPECT_EQ(d.size(), 64u);
  EXPECT_EQ(d.find_first_not_of("0123456789abcdef"), std::string::npos);
  Eigen::VectorXd y = x;
  y[1] = std::nextafter(y[1], 10.0);  // one ulp of one control point
  EXPECT_NE(motionDigest(p, y), d);

  const std::string dir = tempDir("legacy");
  const Certificate c = certify(p, x, test::certifyOn(p, 1));
  std::string text = certificateText(p.hash(), c);
  const auto at = text.find(c.motion_digest);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, c.motion_digest.size(), "5e0c41d7a9b2c3f1");
  std::ofstream(dir + "/old.json") << text;
  try {
    readCertificate(dir + "/old.json");
    ADD_FAILURE() << "a 16-digit digest was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("old.json: field 'motion_digest' '5e0c41d7a9b2c3f1' is a "
                                    "64-bit FNV-1a digest"));
    EXPECT_THAT(e.what(), HasSubstr("certify the solution again"));
  }
}

// readCertificate reads back every entry exactly, and certificateDisagreements finds every
// forged field: a status, an enclosure end, the summary, a point relabelled as the box.
TEST(Io, DisagreementsFindEveryForgedField) {
  const Problem p = dataProblem("planar_reach.yaml");
  const Eigen::VectorXd x = test::bumpMotion(p, {{"joint1", 1.5}, {"joint2", -1.0}}, 0.7);
  const Certificate c = certify(p, x, test::certifyOn(p, 1));
  ASSERT_GT(c.violated, 0);
  const std::string dir = tempDir("forged");
  writeCertificate(dir + "/c.json", p, c);
  const CertificateFile honest = readCertificate(dir + "/c.json");
  ASSERT_EQ(honest.entries.size(), c.entries.size());
  EXPECT_TRUE(certificateDisagreements("c.json", honest, c).empty());
  EXPECT_EQ(honest.taylor_order, c.taylor_order);
  EXPECT_EQ(honest.max_depth, c.max_depth);
  EXPECT_TRUE(honest.point.empty());

  std::size_t v = 0;
  while (c.entries[v].status != Status::violated) ++v;
  CertificateFile forged = honest;
  forged.entries[v].status = "proven";
  auto lines = certificateDisagreements("c.json", forged, c);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0],
              HasSubstr("c.json: entries[" + std::to_string(v) + "] (" + c.entries[v].constraint));
  EXPECT_THAT(lines[0], HasSubstr("status proven, re-derived violated"));

  forged = honest;
  forged.entries[0].enclosure_hi = std::nextafter(forged.entries[0].enclosure_hi, -1e300);
  lines = certificateDisagreements("c.json", forged, c);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], HasSubstr("enclosure"));

  forged = honest;
  forged.violated = 0;
  forged.all_proven = true;
  lines = certificateDisagreements("c.json", forged, c);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], HasSubstr("summary"));

  forged = honest;
  forged.point = "payload[tip].mass=0.1";
  lines = certificateDisagreements("c.json", forged, c);
  ASSERT_FALSE(lines.empty());
  EXPECT_THAT(lines[0], HasSubstr("certified at payload[tip].mass=0.1, re-derived for the box"));

  forged = honest;
  forged.entries.pop_back();
  EXPECT_FALSE(certificateDisagreements("c.json", forged, c).empty());
}

TEST(Io, InfiniteBoundsAreWrittenAsStrings) {
  // Contact rows have one infinite bound (friction >= 0): JSON has no infinity.
  const Problem p = dataProblem("arm7_reach.yaml");
  const Certificate c = certify(p, p.initialGuess(), test::certifyOn(p, 2));
  const std::string path = tempDir("inf") + "/certificate.json";
  writeCertificate(path, p, c);
  const json j = json::parse(slurp(path));
  bool found = false;
  for (const auto& e : j["entries"]) {
    if (e["constraint"] == "friction") {
      EXPECT_EQ(e["bounds"][1], "inf");
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(Io, ModelsFileHoldsTheFourModelsOfOneRow) {
  const Problem p = dataProblem("planar_swing.yaml");
  const Eigen::VectorXd x = test::bumpMotion(p, {{"joint1", 0.5}}, 2.0);
  const std::string path = tempDir("models") + "/models.json";
  writeModels(path, p, x, "torque[joint2]");
  const json j = json::parse(slurp(path));
  EXPECT_EQ(j["format"], "sipline-models/1");
  EXPECT_EQ(j["row"], "torque[joint2]");
  ASSERT_EQ(j["models"].size(), 4u);
  for (const auto& m : j["models"]) {
    SCOPED_TRACE(m["order"].dump() + " " + m["remainder"].get<std::string>());
    ASSERT_EQ(m["intervals"].size(), static_cast<std::size_t>(p.numIntervals()));
    for (const auto& iv : m["intervals"]) {
      EXPECT_EQ(iv["coefficients"].size(), m["order"].get<std::size_t>() + 1);
      const double lo = iv["enclosure"][0], hi = iv["enclosure"][1];
      const double smin = iv["sampled"][0], smax = iv["sampled"][1];
      if (m["remainder"] == "none") {
        EXPECT_EQ(iv["remainder"][0].get<double>(), 0.0);
        EXPECT_EQ(iv["remainder"][1].get<double>(), 0.0);
      } else {
        EXPECT_LE(lo, smin);  // the rigorous enclosure holds the samples
        EXPECT_GE(hi, smax);
      }
      EXPECT_LE(smin, smax);
    }
  }
  EXPECT_THROW(writeModels(path, p, x, "torque[elbow]"), std::invalid_argument);
  // Default row: the torque row with the smallest relative margin.
  writeModels(path, p, x, "");
  EXPECT_THAT(json::parse(slurp(path))["row"].get<std::string>(), HasSubstr("torque["));
}

// A column named after a frame with a comma and a quote in its name is one quoted CSV field
// (RFC 4180), as Python's csv module reads it back.
TEST(Io, TrajectoryCsvQuotesNamesWithCommas) {
  MotionSamples m;
  m.columns = {"t", "x:hand,left", "y:the \"tip\"", "z:plain"};
  m.values = {{0.0, 1.0, 2.0, 3.0}};
  const std::string path = tempDir("trajectory_quoted") + "/trajectory.csv";
  writeTrajectory(path, m);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,\"x:hand,left\",\"y:the \"\"tip\"\"\",z:plain");
}

TEST(Io, TrajectoryCsvSamplesTheMotion) {
  const Problem p = dataProblem("planar_swing.yaml");
  const Eigen::VectorXd x = test::bumpMotion(p, {{"joint1", 0.5}, {"joint2", 0.2}}, 2.0);
  const std::string path = tempDir("trajectory") + "/trajectory.csv";
  writeTrajectory(path, p, x, 11);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> cols;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  const int n = p.numJoints();
  const std::size_t expected = 1 + 4 * n + 8 + 3 * p.model().frames().size();
  ASSERT_EQ(cols.size(), expected) << header;
  EXPECT_EQ(cols[0], "t");
  EXPECT_EQ(cols[1], "q:joint1");
  EXPECT_EQ(cols[1 + 3 * n], "tau:joint1");
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(std::stod(c));
    ASSERT_EQ(v.size(), expected);
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_NEAR(rows.back()[0], 2.0, 1e-12);
  // q and tau at each instant, against the spline and rnea (10 significant digits written).
  const BSpline spline = p.spline(x);
  Data<double> data(p.model());
  for (const auto& row : rows) {
    const double t = row[0];
    const Eigen::VectorXd q = spline.evaluateAtTime(t, 2.0, 0),
                          v = spline.evaluateAtTime(t, 2.0, 1),
                          a = spline.evaluateAtTime(t, 2.0, 2);
    const Eigen::VectorXd tau = rnea(p.model(), data, q, v, a);
    for (int j = 0; j < n; ++j) {
      EXPECT_NEAR(row[1 + j], q[j], 1e-9 * std::max(1.0, std::fabs(q[j])));
      EXPECT_NEAR(row[1 + 3 * n + j], tau[j], 1e-9 * std::max(1.0, std::fabs(tau[j])));
    }
  }
}

}  // namespace
}  // namespace sipline::sip
