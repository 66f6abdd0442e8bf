#pragma once
// The files HyGear writes into a result folder, so that a new run can clear what an earlier run
// left there (after a crash or SIGKILL, an old table beside no summary.json must not pass for
// the new run's). Only HyGear's own file names are removed; other files are left alone.
#include <string>

namespace hygear::output {

/// True for a name HyGear writes into a result folder (tables, summary.json, exported matrices,
/// and their .part files); `in_vtk` for names inside its vtk/ subfolder.
bool is_result_file_name(const std::string& name, bool in_vtk);

/// Removes every result file of an earlier run from dir (and dir/vtk). Returns how many.
int clear_result_files(const std::string& dir);

}  // namespace hygear::output
