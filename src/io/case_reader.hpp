#pragma once
// Reads a YAML case (doc/case-format.md) into a Model plus the analyses it asks for.
#include <string>
#include <vector>

#include "model/analysis_settings.hpp"
#include "model/model.hpp"

namespace hygear::io {

struct Case {
  Model model;
  AnalysisSettings analyses;
  std::string file;  ///< the YAML file read
};

/// path: a case file, or a folder holding case.yaml. overrides: "dotted.key=value" (--set).
/// Throws InputError (file, line, key, what was expected) on any bad input.
Case read_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same from the text of a case file; file names it in messages and anchors the relative
/// paths it gives (e.g. a torque CSV). For tests and the fuzz harness.
Case read_case_text(const std::string& text, const std::string& file,
                    const std::vector<std::string>& overrides = {});

}  // namespace hygear::io
