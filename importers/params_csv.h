// importers/params_csv.h: parameter trajectories as CSV (a time column, one column per rig
// parameter, optional extra columns).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "schema/param_trajectory.h"

namespace prosodb::importers {

// Reads a CSV with a header row: `time` (seconds) and any of the parameter names
// (OPEN_JAW ...); other columns are ignored; absent parameters are 0. kIo when unreadable;
// kParse naming the file and line for no `time` column, a cell that is not a number, a row
// with another number of cells, or times that do not increase.
schema::ParamTrajectory readParamsCsv(const std::filesystem::path& file);

// Extra per-row columns written after the parameters (e.g. "error_lm_mm", "outcome").
struct ExtraColumn {
    std::string name;
    std::vector<double> values;
};

// Writes `time`, the 19 parameters and the extra columns; NaN as an empty cell. kIo when it
// cannot be written; kInvalidArgument when a column's length differs from the times'.
void writeParamsCsv(const std::filesystem::path& file,
                    const schema::ParamTrajectory& trajectory,
                    const std::vector<ExtraColumn>& extra = {});

}  // namespace prosodb::importers
