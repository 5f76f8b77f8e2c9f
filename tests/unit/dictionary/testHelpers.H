// Helpers for dictionary tests: expect a FatalIOError and inspect its line and text.
#pragma once

#include "dictionary.H"
#include <gtest/gtest.h>
#include <functional>

namespace packFoam::test
{

// Run f, which must throw FatalIOError; return it.
inline FatalIOError expectIOError(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "expected a FatalIOError";
    return FatalIOError("none", "", -1);
}

inline bool contains(const std::string& s, const std::string& part)
{
    return s.find(part) != std::string::npos;
}

} // namespace packFoam::test
