#pragma once
/// @file Small text helpers shared by every reader: strict number parsing, "did you mean".
#include <optional>
#include <string>
#include <vector>

namespace spacetime {

/// Parses a whole string as a double (surrounding spaces allowed; "inf", "-inf", "nan" accepted).
/// Returns nullopt on anything else: trailing junk, empty text, out of range.
std::optional<double> parseDouble(const std::string& text);
/// Parses a whole string as an int; nullopt on junk or overflow.
std::optional<int> parseInt(const std::string& text);
/// Parses "true"/"false" (also "1"/"0"); nullopt otherwise.
std::optional<bool> parseBool(const std::string& text);
/// Splits on white space.
std::vector<std::string> splitWhitespace(const std::string& text);
/// Shortest round-trip text for a double.
std::string formatDouble(double value);
/// `value` to `significantDigits` digits (printf's %g), for messages where a round trip is noise.
std::string formatShort(double value, int significantDigits = 6);
/// Removes leading and trailing white space.
std::string trim(const std::string& text);

/// Levenshtein edit distance.
int editDistance(const std::string& a, const std::string& b);
/// ` (did you mean 'X'?)` for the closest candidate within a small distance, or "" (always for a
/// name longer than 256 characters).
std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates);
/// "a, b, c" of the candidates, for "expected one of ...".
std::string joinNames(const std::vector<std::string>& names, const std::string& sep = ", ");

}  // namespace spacetime
