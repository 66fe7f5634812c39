// The benchmark's data sets (issue 4 item 3): every multi-pose set of the project's shared data folder
// (../shared/data, see its SOURCES.md) with its source point and, where the data has one, its ground truth,
// plus the generated synthetic figure. Each set lists the exact files it reads; sources are either a documented
// hand pick or the automatic choice (choose_source).
#pragma once

#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/eval/run_benchmark.h"
#include "hskel/synth/synthetic_figure.h"

namespace hskel {

// Names of the shared sets, in the benchmark's order: horse-16 (the paper's Table 1 setting: 16 horse poses,
// remeshed to 20k triangles), horse-gallop, cat, lion, crane, samba, wolf, cow, cheburashka, fox-run.
std::vector<std::string> shared_dataset_names();

// Loads the named sets (all when `names` is empty) from `data_dir`. Throws IoError naming the folder when it
// does not exist or a file of a set cannot be read, InvalidInput for an unknown name (the message lists the
// known ones).
std::vector<BenchmarkDataset> load_shared_datasets(const std::string& data_dir,
                                                   const std::vector<std::string>& names = {},
                                                   const Reporter& reporter = silent_reporter());

// The synthetic figure as a data set, named "synthetic": independently meshed poses, its known joints and the
// end of every last bone (the capsule end under each tip) as truth, its head tip vertex as source.
BenchmarkDataset synthetic_dataset(const SyntheticFigureOptions& options = {},
                                   const Reporter& reporter = silent_reporter());

}  // namespace hskel
