#pragma once
/// @file What a run writes into its results folder, besides the trajectories: summary.json and
/// history.csv; and the check that the folder is this setup's to write.
#include <string>
#include <vector>

#include "Core/Tool/SpacetimeTool.h"

namespace spacetime {

/// summary.json's text: the solve (status "Interrupted" after Ctrl-C), its objective's terms,
/// mesh continuation and refinement, violations, causes, soundness and verification.
std::string summaryJson(const SpacetimeTool& tool, const SpacetimeTool::Result& result, const std::string& modelPath);
/// history.csv's text: one row per solver iteration.
std::string historyCsv(const std::vector<IterationRecord>& history);
/// Throws Error when `folder`'s summary.json names a setup file other than `setup` (both known):
/// two setups of the same name would overwrite each other's results.
void refuseAnotherSetupsResults(const std::string& folder, const std::string& setup);

}  // namespace spacetime
