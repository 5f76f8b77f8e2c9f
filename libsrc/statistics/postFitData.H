// postFit's input: the x, y (and sigma, group) columns, chosen by name, of one or several
// plain tables (plainTable.H), rows concatenated in file order, optionally only the rows
// where another column has a given value (-where p=0.7).
#pragma once

#include "plainTable.H"

#include <string>
#include <vector>

namespace packFoam
{

struct FitData
{
    std::string xName, yName, sigmaName, groupName;
    std::string xUnit, yUnit; // "[uJ]" or ""
    std::vector<scalar> x, y, sigma, group; // sigma, group empty unless named
    std::vector<std::string> files;
};

struct FitDataRequest
{
    std::vector<std::string> files;
    std::string x, y, sigma, group; // sigma, group: "" for none
    std::string whereColumn;         // "" for all rows
    scalar whereValue = 0;
};

// FatalError naming the file and its valid columns for a wrong column name; FatalError if no
// row is left.
FitData loadFitData(const FitDataRequest& request);

// "p=0.7" -> (p, 0.7); FatalError naming the option otherwise.
void parseWhere(const std::string& text, std::string& column, scalar& value);

// FatalError naming -output and the input when `output` is one of the `inputs` (the same
// file: compared by device and inode when both exist, so also through symlinks, hard links
// and other spellings of the path; else by canonical path), or an existing directory.
void checkOutputIsNotAnInput(const std::string& output, const std::vector<std::string>& inputs);

// Whitespace-separated words ("a.dat b.dat").
std::vector<std::string> splitWords(const std::string& text);

} // namespace packFoam
