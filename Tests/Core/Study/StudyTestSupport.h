#pragma once
/// @file What the study tests share: a study file of the pendulum swing-up in a fresh folder.
#include <filesystem>
#include <fstream>
#include <string>

#include "Tests/Support/ToolRuns.h"

namespace spacetime::test {

/// Writes `<SpacetimeStudy name="study">` with `body` inside, its setup_file Setups/<setup>.xml
/// (absolute), as study.xml in a fresh folder of the running test; returns its path. The setup
/// line is line 2, so `body` starts on line 3.
inline std::string writeStudyFile(const std::string& body, const std::string& setup = "pendulum_swingup") {
  const std::filesystem::path dir = freshTestFolder("spacetime_study", "study");
  const std::string path = (dir / "study.xml").string();
  std::ofstream(path) << "<SpacetimeStudy name=\"study\">\n"
                      << "  <setup_file>" << kSource << "/Setups/" << setup << ".xml</setup_file>\n"
                      << body << "</SpacetimeStudy>\n";
  return path;
}

}  // namespace spacetime::test
