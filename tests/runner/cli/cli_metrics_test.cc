// End-to-end tests of `irlbench metrics`: the failure-prediction metrics of a decisions CSV
// (reports/trust_metrics.h) on the hand-checked reference vectors, and bad input (exit 2, the
// line named, nothing on stdout).
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "tests/runner/irlbench_process.h"
#include "tests/support/build_paths.h"

namespace {

using irl::runner::test_support::Irlbench;
using irl::runner::test_support::IrlbenchSplit;
using irl::runner::test_support::SplitResult;

const std::string kData = irl::test_support::TestDataDir();

// --- irlbench metrics -------------------------------------------------------------------------

const std::string kMetricsData = kData + "/metrics/";

TEST(CliMetrics, ReferenceVectorV2) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "good_v2_mixed.csv --threshold 0.5 --beta 0.25 --bins 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 8);
  EXPECT_EQ(j["failures"], 3);
  EXPECT_NEAR(j["auroc"].get<double>(), 11.0 / 15, 1e-9);
  EXPECT_NEAR(j["fpr_at_95_tpr"].get<double>(), 0.6, 1e-9);
  EXPECT_NEAR(j["tpr_at_beta_fpr"].get<double>(), 2.0 / 3, 1e-9);
  EXPECT_NEAR(j["gs_at_beta_fpr"].get<double>(), 0.8, 1e-9);
  EXPECT_NEAR(j["aurc"].get<double>(), 1.777380952380952 / 8, 1e-9);
  EXPECT_NEAR(j["ece"].get<double>(), 0.175, 1e-9);
  EXPECT_NEAR(j["mce"].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(j["brier"].get<double>(), 0.225, 1e-9);
  EXPECT_EQ(j["at_threshold"]["tp"], 2);
  EXPECT_EQ(j["at_threshold"]["fp"], 2);
  EXPECT_EQ(j["at_threshold"]["tn"], 3);
  EXPECT_EQ(j["at_threshold"]["fn"], 1);
  EXPECT_NEAR(j["at_threshold"]["npv"].get<double>(), 0.75, 1e-9);
  EXPECT_NEAR(j["at_threshold"]["acc"].get<double>(), 0.625, 1e-9);
  EXPECT_EQ(j["roc"].size(), 9u);
  // Pretty-printed, one object, the same bytes every time.
  EXPECT_EQ(r.out, j.dump(2) + "\n");
  EXPECT_EQ(IrlbenchSplit("metrics " + kMetricsData + "good_v2_mixed.csv --threshold 0.5 --beta 0.25 --bins 4").out,
            r.out);
}

TEST(CliMetrics, DefaultsAndExtraColumns) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "good_v3_extra_columns_crlf_bom.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["threshold"], 0.5);
  EXPECT_EQ(j["beta"], 0.15);
  EXPECT_EQ(j["bins"], 10);
  EXPECT_EQ(j["reliability"].size(), 10u);
  EXPECT_NEAR(j["auroc"].get<double>(), 0.59375, 1e-9);
  // beta = .15 < the first FPR step (.25) of V3: only the origin qualifies.
  EXPECT_EQ(j["tpr_at_beta_fpr"], 0.0);
  EXPECT_TRUE(j["threshold_at_beta_fpr"].is_null());
}

TEST(CliMetrics, OneClassGivesNulls) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "good_v5_no_failures.csv --bins 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"auroc", "fpr_at_95_tpr", "tpr_at_beta_fpr", "gs_at_beta_fpr", "roc"}) {
    EXPECT_TRUE(j[k].is_null()) << k;
  }
  EXPECT_NEAR(j["ece"].get<double>(), 0.475, 1e-9);
  EXPECT_EQ(j["aurc"], 0.0);
  EXPECT_EQ(r.out.find("NaN"), std::string::npos);
}

TEST(CliMetrics, BadCsvExitsTwoNamingTheLineAndPrintsNothing) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "bad_wrong_is_2.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("bad_wrong_is_2.csv: line 7: wrong must be 0 or 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("got \"2\""), std::string::npos) << r.err;
  const SplitResult nan = IrlbenchSplit("metrics " + kMetricsData + "bad_tau_nan.csv");
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_EQ(nan.out, "");
  EXPECT_NE(nan.err.find("bad_tau_nan.csv: line 3: tau must be a finite number"), std::string::npos) << nan.err;
  const SplitResult missing = IrlbenchSplit("metrics " + kMetricsData + "no_such_file.csv");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.out, "");
  EXPECT_NE(missing.err.find("no_such_file.csv: no such file"), std::string::npos) << missing.err;
}

TEST(CliMetrics, BadOptionsExitTwoAndPrintNothing) {
  const std::string csv = kMetricsData + "good_v1_perfect.csv";
  for (const char* opt : {"--bins 0", "--bins -3", "--bins x", "--beta 1.5", "--beta -0.1", "--beta nan",
                          "--threshold nan", "--threshold inf", "--threshold abc", "--frobnicate"}) {
    const SplitResult r = IrlbenchSplit("metrics " + csv + " " + opt);
    EXPECT_EQ(r.exit_code, 2) << opt << ": " << r.err;
    EXPECT_EQ(r.out, "") << opt;
    EXPECT_FALSE(r.err.empty()) << opt;
  }
  EXPECT_EQ(IrlbenchSplit("metrics").exit_code, 2);
  EXPECT_EQ(IrlbenchSplit("metrics --help").exit_code, 0);
  EXPECT_NE(Irlbench("--help").output.find("metrics"), std::string::npos);
}

}  // namespace
