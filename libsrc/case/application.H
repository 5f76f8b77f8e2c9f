// runApplication: the frame of every packFoam main().
//
//   int main(int argc, char* argv[])
//   {
//       packFoam::argList args("initPack", "Creates the initial packing of a case");
//       args.addBoolOption("overwrite", "replace an existing time 0");
//       return packFoam::runApplication(args, argc, argv, [&](const packFoam::argList& args)
//       {
//           packFoam::Time runTime(args);
//           ...
//           return 0;
//       });
//   }
//
// It parses the command line (-help prints the usage table and returns 0), prints the
// banner, runs the body, and turns a FatalIOError / FatalError (or any std::exception)
// into its text on stderr and exit code 1, so a failing application writes nothing more
// and the shell (and RunFunctions' runApplication) sees the failure.
#pragma once

#include "argList.H"

#include <functional>

namespace packFoam
{

using ApplicationBody = std::function<int(const argList& args)>;

int runApplication(argList& args, int argc, char* argv[], const ApplicationBody& body);

// Shorthand for applications without options of their own.
int runApplication(int argc, char* argv[], const std::string& executable,
                   const std::string& synopsis, const ApplicationBody& body);

} // namespace packFoam
