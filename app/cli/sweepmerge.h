// Gathering a sweep that ran as slices or as a job list: sweep.csv written from the run files
// of the folder in plan order, after checking that every run file is the plan's.
#pragma once

#include "cli.h"
#include "sweep.h"

#include <iosfwd>
#include <optional>
#include <string>

namespace gyro::app {

// --merge DIR: exit 0 when every run is complete; 3 when some are missing or unfinished (they
// are listed, and sweep.csv holds the complete ones); 2 when the folder holds another sweep's
// files. With --resume the missing runs are run first (--jobs at a time).
int runMerge(const CommandLine& cl, std::ostream& out, std::ostream& err);
// The same for a folder: `given`, when there is one, must be the folder's plan (or is taken as
// it when the folder has none); options.resume, jobs and figuresDir apply.
int mergeSweep(const std::string& folder, const std::optional<SweepPlan>& given, const SweepOptions& options, std::ostream& out,
               std::ostream& err);

}  // namespace gyro::app
