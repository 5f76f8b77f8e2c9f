// The function object `settleControl`: a pile at rest (K/U_g below a threshold for a duration) stops the run.
// Columns and keys: functionObjects.H, doc/functionObjects.md.
#pragma once

#include "functionObject.H"
#include "energyFunctionObject.H"
#include "dictionary.H"
#include "error.H"

#include <cmath>
#include <cstdio>

namespace packFoam
{

// A pile at rest: K/U_g below a threshold at every sample for a duration.
class SettleControlFO : public FunctionObject
{
public:
    SettleControlFO(std::string name, const Dictionary& d)
        : FunctionObject(std::move(name), d),
          threshold_(d.getOrDefault<scalar>("KUgBelow", 1e-4)),
          duration_(d.getDimensionedOrDefault<scalar>("duration", dimTime, 5e-4)),
          minTime_(d.getDimensionedOrDefault<scalar>("minTime", dimTime, 0))
    {
        if (!(threshold_ > 0)) throw FatalIOError("KUgBelow must be > 0", d.file(), d.line());
        if (duration_ < 0) throw FatalIOError("duration must be >= 0", d.file(), d.line());
    }
    static constexpr const char* typeName = "settleControl";
    std::string type() const override { return typeName; }
    std::string description() const override
    {
        return "stops the run when K/U_g < " + str(threshold_) + " at every sample for " + str(duration_)
               + " s (t >= " + str(minTime_) + " s); belowSince = start of the current run below";
    }
    std::vector<std::string> columns(const FunctionObjectState&) const override
    {
        return {"K/Ug [-]", "belowSince [s]", "settled [-]"};
    }
    std::vector<scalar> values(const FunctionObjectState& s) override
    {
        const EnergyAnalysis e = energiesOf(s);
        const scalar ratio = e.ratio();
        if (ratio < threshold_)
        {
            if (std::isnan(belowSince_)) belowSince_ = sampleTime_;
        }
        else belowSince_ = std::nan("");
        if (!settled_ && !std::isnan(belowSince_) && sampleTime_ - belowSince_ >= duration_ && sampleTime_ >= minTime_)
        {
            settled_ = true;
            message_ = "settleControl " + name_ + ": K/U_g < " + str(threshold_) + " at every sample since t = "
                       + str(belowSince_) + " s (" + str(sampleTime_ - belowSince_) + " s): the pile is at rest; "
                       + "settling time " + str(belowSince_) + " s; stopping at t = " + str(sampleTime_) + " s";
        }
        return {ratio, belowSince_, settled_ ? scalar(1) : scalar(0)};
    }
    bool stopRequested() const override { return settled_; }
    // The window below the threshold goes on across a restart.
    void writeState(Dictionary& d) const override
    {
        FunctionObject::writeState(d);
        if (!std::isnan(belowSince_)) d.setTokens("belowSince", toTokens(belowSince_, 17));
    }
    void readState(const Dictionary& d) override
    {
        FunctionObject::readState(d);
        belowSince_ = d.found("belowSince") ? d.get<scalar>("belowSince") : std::nan("");
    }
    std::string stopMessage() const override { return message_; }

private:
    static std::string str(scalar x)
    {
        char b[32];
        std::snprintf(b, sizeof b, "%.6g", x);
        return b;
    }
    scalar threshold_;
    scalar duration_;
    scalar minTime_;
    scalar belowSince_ = std::nan("");
    bool settled_ = false;
    std::string message_;
};

} // namespace packFoam
