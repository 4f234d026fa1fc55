#pragma once
/// @file A study variant's setup: the base setup with the variant's values put in.
#include <memory>
#include <string>

#include "Core/Study/SpacetimeStudy.h"
#include "Core/Tool/SpacetimeTool.h"

namespace spacetime {

class Registry;

/// Checks that each value of each sweep can be put into the study's setup: the path names a
/// property (of the setup, or of its .osim model after "model:"), the value is valid text for it,
/// and the component holding it still validates. Throws InputError at the sweep's line, naming
/// the value and, for a path that names nothing, what is there ("did you mean").
void checkStudyAssignments(const SpacetimeStudy& study, Registry& registry);

/// The setup of `variant`: the study's setup read afresh, each assignment put in. Model values
/// go into a copy of the model file, `folder`/model.osim (written atomically; the setup's
/// model_file then names it). A multi-start variant's guess, MultiStart::guessForStart() of the
/// setup's generated guess, is written to `folder`/initial_guess.sto and named by the setup's
/// initial_guess; a continuation variant's is `startFrom` (the previous variant's solution.sto)
/// when that is not empty, a guess near a solution (SpacetimeTool::setInitialGuessNearSolution). The results directory is `folder`. Throws Error/InputError.
std::unique_ptr<SpacetimeTool> variantSetup(const SpacetimeStudy& study, const StudyVariant& variant,
                                            Registry& registry, const std::string& folder,
                                            const std::string& startFrom = "");

}  // namespace spacetime
