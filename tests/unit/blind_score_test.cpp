// The blind test's pieces on their own: SHA-256 against the FIPS 180-4 examples, the seal that
// refuses changed labels, the lab's recorded curve (toe, stop, noise) against its closed form,
// and the score of a hand-made set of outcomes counted by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

#include "base/sha256.h"
#include "base/splitmix.h"
#include "diagnose/attribution.h"
#include "diagnose/blind.h"
#include "diagnose/blind_score.h"
#include "diagnose/features.h"
#include "support.h"

namespace stalk::test {
namespace {

using namespace stalk::diagnose;

TEST_CASE("a recorded curve keeps only rows that advance at the CSV's resolution", "[blind]") {
  // 1.0000004 µm rounds to the 0.001000 mm of the row before: the reader would refuse it.
  const std::string csv =
      diagnose::curve_csv({0.0, 1e-6, 1.0000004e-6, 2e-6, 1.9e-6}, {1.0, 2.0, 3.0, 4.0, 5.0});
  CHECK(csv == "displacement,force\n0.000000,1.000000\n0.001000,2.000000\n0.002000,4.000000\n");
}

TEST_CASE("SHA-256 of the FIPS 180-4 examples", "[blind]") {
  CHECK(base::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(base::sha256_hex("abc") ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(base::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(base::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("splitmix64 gives the reference generator's outputs", "[blind]") {
  // The reference generator (Vigna's splitmix64.c) from state 0: each output is the mix of the
  // state after one more golden-ratio increment.
  CHECK(base::splitmix64(0) == 0xe220a8397b1dcdafULL);
  CHECK(base::splitmix64(0x9e3779b97f4a7c15ULL) == 0x6e789e6aa1b965f4ULL);
  CHECK(base::splitmix64(2 * 0x9e3779b97f4a7c15ULL) == 0x06c45d188009454fULL);
}

TEST_CASE("a truth's level is what the absorbed parameters cannot imitate", "[blind]") {
  // Two absorbed parameters, the second a multiple of the first (rank 1), over four rows.
  Eigen::MatrixXd j(4, 2);
  j << 1, 2, 1, 2, 0, 0, 0, 0;
  // A shift the parameters imitate exactly has no level, however large.
  const Eigen::Vector4d absorbed(7.0, 7.0, 0.0, 0.0);
  CHECK(diagnose::unabsorbed(absorbed, j).norm() == Approx(0.0).margin(1e-12));
  // The rest of a shift is its part orthogonal to the columns: here (−1, 1, 3, 0) of
  // (4, 6, 3, 0), so the level is √11.
  const Eigen::Vector4d shift(4.0, 6.0, 3.0, 0.0);
  const Eigen::VectorXd left = diagnose::unabsorbed(shift, j);
  CHECK(left(0) == Approx(-1.0));
  CHECK(left(1) == Approx(1.0));
  CHECK(left(2) == Approx(3.0));
  CHECK(left.norm() == Approx(std::sqrt(11.0)));
  // With no absorbed parameters every SD of the shift counts.
  CHECK(diagnose::unabsorbed(shift, Eigen::MatrixXd(4, 0)).norm() == Approx(std::sqrt(61.0)));
}

TEST_CASE("the sealed labels are refused once changed", "[blind]") {
  const std::filesystem::path dir = fresh_folder("blind_seal");
  const std::string text =
      R"([{"id": "D01", "kind": "null", "effect": "", "level": 0, "strength": 0, )"
      R"("clamped": false, "seed": 7}])"
      "\n";
  std::ofstream(dir / "labels.json") << text;
  const std::string hash = base::sha256_hex(text);
  std::ofstream(dir / "labels.sha256") << hash << "  labels.json\n";
  const std::vector<TruthLabel> labels = open_labels(dir, hash);
  REQUIRE(labels.size() == 1);
  CHECK(labels[0].id == "D01");
  CHECK(labels[0].kind == "null");
  CHECK(labels[0].seed == 7);
  std::ofstream(dir / "labels.json") << text.substr(0, text.size() - 1) << " \n";
  CHECK_THROWS_WITH(open_labels(dir, hash), Catch::Contains("the labels have changed"));
}

TEST_CASE("the lab's curve: a seating toe, the machine's stop, force noise", "[blind]") {
  // A linear specimen, 100 N/mm to 10 mm.
  std::vector<double> d, f;
  for (int k = 0; k <= 10000; ++k)
    d.push_back(1e-6 * k), f.push_back(1e5 * 1e-6 * k);
  std::vector<double> rd, rf;
  recorded_curve(d, f, 0.0, 0.0, 0.05, 0.0, 0.0, 1, rd, rf);
  CHECK(rd == d);
  CHECK(rf == f);

  // A toe t = 0.2 mm with F_t = 0.05 · 1000 N: δ' = δ + t (1 − e^(−F/50 N)).
  const double t = 2e-4;
  recorded_curve(d, f, 0.0, t, 0.05, 0.0, 0.0, 1, rd, rf);
  REQUIRE(rd.size() == d.size());
  for (const std::size_t k : {std::size_t{100}, std::size_t{2000}, std::size_t{10000}})
    STALK_CHECK_REL(rd[k], d[k] + t * (1 - std::exp(-f[k] / 50.0)), 1e-12);
  // Its stiffness at first is that of the specimen and the toe in series, 1/(1/k + t/F_t).
  STALK_CHECK_REL((rf[1] - rf[0]) / (rd[1] - rd[0]), 1.0 / (1e-5 + t / 50.0), 1e-3);

  // A compliance of 20 µm/N with the machine stopping at 5 mm: δ' = 3 δ, so δ ends at 5/3 mm.
  recorded_curve(d, f, 2e-5, 0.0, 0.05, 5e-3, 0.0, 1, rd, rf);
  CHECK(rd.back() <= 5e-3);
  CHECK(rd.back() > 5e-3 - 3e-6);
  STALK_CHECK_REL(rf.back(), 1e5 * rd.back() / 3.0, 1e-9);

  // Noise of SD 1 % of the peak (1000 N): the residuals' mean and SD over 10001 rows.
  recorded_curve(d, f, 0.0, 0.0, 0.05, 0.0, 0.01, 42, rd, rf);
  std::vector<double> r;
  for (std::size_t k = 0; k < rf.size(); ++k)
    r.push_back(rf[k] - f[k]);
  const Stats s = stats(r);
  CHECK(std::abs(s.mean) < 4 * 10.0 / std::sqrt(10001.0));
  STALK_CHECK_REL(s.sd, 10.0, 0.03);
}

TEST_CASE("the score of outcomes counted by hand", "[blind]") {
  BlindTest b;
  BlindResult r;
  const auto label = [&](std::string kind, std::string effect, double level, double strength) {
    TruthLabel l;
    l.id = "D" + std::to_string(r.labels.size() + 1);
    l.kind = std::move(kind), l.effect = std::move(effect), l.level = level;
    l.strength = strength;
    r.labels.push_back(l);
  };
  const auto outcome = [&](std::vector<std::string> ranking, std::string verdict, std::string named,
                           double closure, bool oracle, double oracle_closure,
                           double oracle_strength) {
    BlindOutcome o;
    o.id = r.labels[r.outcomes.size()].id;
    o.ranking = std::move(ranking), o.verdict = std::move(verdict), o.named = std::move(named);
    o.closure = closure, o.oracle = oracle, o.oracle_closure = oracle_closure;
    o.oracle_strength = oracle_strength, o.linear_strength = 0.5 * oracle_strength;
    r.outcomes.push_back(o);
  };
  // Four effect datasets at 2 SD: first, second, fourth in the ranking, and first but at 1 SD.
  label("effect", "a", 2, 1.0);
  outcome({"a", "b", "c"}, "explained", "a", 0.9, true, 0.9, 1.1);
  label("effect", "a", 2, 1.0);
  outcome({"b", "a", "c"}, "partly explained", "b", 0.3, true, 0.6, 1.3);
  label("effect", "b", 4, 2.0);
  outcome({"a", "c", "d", "b"}, "unexplained", "", 0.0, true, 0.5, 1.0);
  label("effect", "b", 1, 1.0);
  outcome({"b"}, "consistent", "", 1.0, true, 1.0, 1.0);
  // Two nulls (one false positive) and one outside truth called unexplained.
  label("null", "", 0, 0);
  outcome({"a"}, "consistent", "", 1.0, false, 0, 0);
  label("null", "", 0, 0);
  outcome({"a"}, "explained", "a", 1.0, false, 0, 0);
  label("outside", "t", 2, 0.1);
  outcome({"c"}, "unexplained", "", 0.2, false, 0, 0);

  const BlindScore s = score_blind_test(b, r);
  CHECK(s.top1.hits == 1);
  CHECK(s.top1.total == 3);
  CHECK(s.top3.hits == 2);
  CHECK(s.named.hits == 1);
  CHECK(s.top1_by_level.at(1.0).hits == 1);
  CHECK(s.top1_by_level.at(2.0).total == 2);
  CHECK(s.null_false_positive.hits == 1);
  CHECK(s.null_false_positive.total == 2);
  CHECK(s.unexplained.hits == 1);
  CHECK(s.outside_named.hits == 0);
  // Closure ratios 1, 0.5 and 0: mean 0.5, median 0.5.
  CHECK(s.closure_n == 3);
  STALK_CHECK_REL(s.closure_ratio, 0.5, 1e-12);
  STALK_CHECK_REL(s.closure_ratio_median, 0.5, 1e-12);
  // Strength errors 0.1, 0.3, 0.5: median 0.3; the linear ones 0.45, 0.35, 0.75: median 0.45.
  STALK_CHECK_REL(s.strength_error, 0.3, 1e-12);
  STALK_CHECK_REL(s.linear_strength_error, 0.45, 1e-12);
  CHECK_FALSE(s.top1_met);
  CHECK_FALSE(s.null_met);
  CHECK_FALSE(s.closure_met);
  // The confusion matrix: truths a, b, none, outside: t against a, b, consistent, unexplained.
  CHECK(s.truths == std::vector<std::string>{"a", "b", "none", "outside: t"});
  CHECK(s.outcomes == std::vector<std::string>{"a", "b", "consistent", "unexplained"});
  CHECK(s.confusion ==
        std::vector<std::vector<int>>{{1, 1, 0, 0}, {0, 0, 1, 1}, {1, 0, 1, 0}, {0, 0, 0, 1}});
}

/// P(X ≤ x) of the binomial (n, p), summed term by term.
double binomial_cdf(int x, int n, double p) {
  double sum = 0.0;
  for (int k = 0; k <= x; ++k)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                    k * std::log(p) + (n - k) * std::log1p(-p));
  return sum;
}

TEST_CASE("a rate's exact interval has the Clopper–Pearson bounds", "[blind]") {
  // At the ends the beta quantiles have closed forms: 0 of n gives [0, 1 − (α/2)^(1/n)], n of n
  // [(α/2)^(1/n), 1], 1 of n a lower bound 1 − (1 − α/2)^(1/n) and n − 1 of n an upper bound
  // (1 − α/2)^(1/n).
  const double a2 = 0.025;
  for (const int n : {1, 2, 6, 30}) {
    const Interval none = clopper_pearson({0, n});
    CHECK(none.low == 0.0);
    STALK_CHECK_REL(none.high, 1 - std::pow(a2, 1.0 / n), 1e-12);
    const Interval all = clopper_pearson({n, n});
    STALK_CHECK_REL(all.low, std::pow(a2, 1.0 / n), 1e-12);
    CHECK(all.high == 1.0);
    if (n == 1) continue;
    STALK_CHECK_REL(clopper_pearson({1, n}).low, 1 - std::pow(1 - a2, 1.0 / n), 1e-12);
    STALK_CHECK_REL(clopper_pearson({n - 1, n}).high, std::pow(1 - a2, 1.0 / n), 1e-12);
  }
  // Inside, each bound is the p at which the binomial tail beyond the count is α/2:
  // P(X ≥ x | p_lo) = P(X ≤ x | p_hi) = α/2.
  for (const Rate r : {Rate{2, 30}, Rate{7, 8}, Rate{2, 6}, Rate{13, 25}}) {
    const Interval ci = clopper_pearson(r);
    CHECK(1 - binomial_cdf(r.hits - 1, r.total, ci.low) == Approx(a2).epsilon(1e-9));
    CHECK(binomial_cdf(r.hits, r.total, ci.high) == Approx(a2).epsilon(1e-9));
    CHECK(ci.low < r.value());
    CHECK(ci.high > r.value());
  }
  // 7 of 8: from 47.35 %, as tables of the exact interval give it.
  CHECK(clopper_pearson({7, 8}).low == Approx(0.4735).margin(1e-4));
  // No datasets: the whole range.
  CHECK(clopper_pearson({0, 0}).low == 0.0);
  CHECK(clopper_pearson({0, 0}).high == 1.0);
}

TEST_CASE("a truth specimen's bow scatters about the model's, mirrored and capped", "[blind]") {
  const double e0 = 0.5e-3, sd = 0.2e-3;
  CHECK(specimen_bow(e0, sd, 0.0) == e0);
  STALK_CHECK_REL(specimen_bow(e0, sd, -2.0), 0.1e-3, 1e-12);
  STALK_CHECK_REL(specimen_bow(e0, sd, -4.0), 0.3e-3, 1e-12);  // |0.5 − 0.8| mm: mirrored
  STALK_CHECK_REL(specimen_bow(e0, sd, 2.0), 0.9e-3, 1e-12);
  STALK_CHECK_REL(specimen_bow(e0, sd, 5.0), 1.1e-3, 1e-12);  // at most e₀ + 3 sd
}

TEST_CASE("a blind test of nulls alone scores no effect target as missed", "[blind]") {
  BlindTest b;
  BlindResult r;
  for (int k = 0; k < 2; ++k) {
    TruthLabel l;
    l.id = "D" + std::to_string(k + 1), l.kind = "null";
    r.labels.push_back(l);
    BlindOutcome o;
    o.id = l.id, o.ranking = {"a"}, o.verdict = "consistent";
    o.closure = k == 0 ? 0.95 : std::nan("");  // the second had no gap above the noise floor
    r.outcomes.push_back(o);
  }
  const BlindScore s = score_blind_test(b, r);
  CHECK(s.null_met);
  const std::string lines = score_lines(b, s);
  CHECK(lines.find("NOT met") == std::string::npos);
  CHECK(lines.find("top-1 — (target 80 %, nothing to score)") != std::string::npos);
  // 0 of 2 has the exact interval [0, 1 − 0.025^(1/2)] = [0, 84 %].
  CHECK(lines.find("null false positives 0 % (0/2; 95 % CI 0–84 %) (target at most 10 %, met)") !=
        std::string::npos);
  CHECK(lines.find("closure over the oracle's — (target 70 %, nothing to score)") !=
        std::string::npos);
  const auto dir = fresh_folder("blind-nulls");
  write_blind_report(b, r, s, dir);
  std::ifstream in(dir / "report.md");
  const std::string md{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  CHECK(md.find("| 95 % |") != std::string::npos);
  CHECK(md.find("nan") == std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stalk::test
