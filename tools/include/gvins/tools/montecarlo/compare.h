#pragma once
/// `gvins montecarlo --compare A.yaml B.yaml`: two studies that differ only in their configuration, over the same
/// seeds (DIR/a and DIR/b, each a study folder of its own), and the paired differences b − a per metric over the
/// seeds that are ok in both. A pure function of the two folders, like the aggregation.

#include <string>
#include <vector>

#include "gvins/tools/montecarlo/aggregate.h"

namespace gvins::tools::montecarlo {

/// Paired differences d = b − a of one metric over the seeds ok in both studies.
struct PairedDifference {
  std::string name;
  std::string unit;
  std::size_t n = 0;    ///< seeds ok in both that have the metric (0: the fields below are 0)
  double mean_a = 0.0;  ///< mean of a over those seeds
  double mean_b = 0.0;
  double mean = 0.0;  ///< mean of d
  double std = 0.0;   ///< population standard deviation of d
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::size_t b_lower = 0;  ///< seeds where b has the smaller value (d < 0: b better for an error metric)
};

struct StudyComparison {
  StudySummary a, b;
  std::vector<PairedDifference> metrics;  ///< seedMetrics() order
};

/// The sub-folders of a comparison folder.
std::string compareDirA(const std::string& dir);
std::string compareDirB(const std::string& dir);

/// Aggregates DIR/a and DIR/b and pairs them. InputError when the two studies differ in anything but --config.
StudyComparison compareStudies(const std::string& dir);

/// compare.json / compare.md text (10 significant digits, no times).
std::string comparisonJson(const StudyComparison& c);
std::string comparisonMarkdown(const StudyComparison& c);

/// Writes both studies' reports, compare.json and compare.md into `dir`.
void writeComparisonReport(const std::string& dir, const StudyComparison& c);

}  // namespace gvins::tools::montecarlo
