#include "application.H"

#include "error.H"
#include "messageStream.H"

#include <iostream>

namespace packFoam
{

int runApplication(argList& args, int argc, char* argv[], const ApplicationBody& body)
{
    try
    {
        args.parse(argc, argv);
        if (args.helpRequested())
        {
            args.printUsage(std::cout);
            return 0;
        }
        if (args.bannerEnabled()) args.printBanner(Info());
        return body(args);
    }
    catch (const FatalError& e) // FatalIOError too: what() holds file, line and keyword
    {
        std::cout.flush();
        std::cerr << e.what() << std::endl;
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cout.flush();
        std::cerr << "\n--> packFoam FATAL ERROR:\n" << e.what() << "\n" << std::endl;
        return 1;
    }
}

int runApplication(int argc, char* argv[], const std::string& executable,
                   const std::string& synopsis, const ApplicationBody& body)
{
    argList args(executable, synopsis);
    return runApplication(args, argc, argv, body);
}

} // namespace packFoam
