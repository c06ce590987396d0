/*---------------------------------------------------------------------------*\
Class
    Foam::progressMeter

Description
    The run's progress in the log, for cfddem.progress and the terminal:
    simulated time, share done, particles, wall time and the time left,
    every few wall seconds and at every write time and the end. The time
    left comes from the recent rate: simulated seconds per wall second over
    the last 5 % of the wall time so far (at least the last 30 s). The cost
    of a step changes as the bed fills or drains, so a whole-run average
    lags behind it. Times are written h:mm:ss.
\*---------------------------------------------------------------------------*/

#ifndef progressMeter_H
#define progressMeter_H

#include "Time.H"
#include "clockTime.H"

#include <cmath>
#include <cstdio>
#include <deque>
#include <utility>

namespace Foam
{

class progressMeter
{
    const Time& runTime_;
    const scalar tStart_;
    const scalar tEnd_;

    //- Wall time from the start of the time loop
    clockTime wallClock_;

    //- Wall time of the last line written
    scalar lastLine_;

    //- (wall, simulated) time samples, oldest first, back to one window
    std::deque<std::pair<scalar, scalar>> samples_;

    //- Added to the percentage done before it is rounded down
    static constexpr scalar percentRoundOff = 1e-6;

    //- Longer times are written as unknown
    static constexpr scalar maxSeconds = 1e12;

public:

    static constexpr scalar windowFraction = 0.05;
    static constexpr scalar minWindow = 30;

    //- Wall seconds between two lines (other than at write times)
    static constexpr scalar lineInterval = 5;

    explicit progressMeter(const Time& runTime)
    :
        runTime_(runTime),
        tStart_(runTime.startTime().value()),
        tEnd_(runTime.endTime().value()),
        wallClock_(),
        lastLine_(-GREAT)
    {
        samples_.emplace_back(0, tStart_);
    }

    //- Wall seconds since the time loop started
    scalar elapsed() const { return wallClock_.elapsedTime(); }

    //- The progress line, when one is due (the end of a CFD step)
    void write(const label nParticles)
    {
        const scalar wall = elapsed();
        // Each rank decides by its own clock, so nothing here may be a
        // collective: Time::run() is not a query (it executes the function
        // objects, with their reductions), and a rank that called it while
        // the other did not hung the job in the next collective
        const bool lastStep =
            runTime_.value()
         >= runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
        if (wall - lastLine_ < lineInterval && !runTime_.writeTime() && !lastStep)
        {
            return;
        }
        lastLine_ = wall;
        const scalar t = runTime_.value();
        const scalar done = (t - tStart_)/max(tEnd_ - tStart_, VSMALL);
        const scalar left = secondsLeft(wall, t);
        // the share done rounded down, a whole percent reached at its time
        Info<< "Progress: t = " << t << " s, "
            << label(100*done + percentRoundOff) << " % done, particles "
            << nParticles << ", elapsed " << hms(wall)
            << ", ETA " << hms(left) << nl << endl;
    }

    //- Add the sample (wall, t); the wall seconds left, negative while unknown
    scalar secondsLeft(const scalar wall, const scalar t)
    {
        samples_.emplace_back(wall, t);
        const scalar window = std::max(minWindow, windowFraction*wall);
        // keep the newest sample that is still at least one window old
        while (samples_.size() > 2 && wall - samples_[1].first >= window)
        {
            samples_.pop_front();
        }
        if (t >= tEnd_)
        {
            return 0;
        }
        const scalar dWall = wall - samples_.front().first;
        const scalar dt = t - samples_.front().second;
        if (dWall <= 0 || dt <= 0)
        {
            return -1;
        }
        return (tEnd_ - t)*dWall/dt;
    }

    //- Seconds as h:mm:ss ("-:--:--" when negative or unknown)
    static word hms(const scalar seconds)
    {
        if (!(seconds >= 0) || seconds > maxSeconds)
        {
            return word("-:--:--", false);
        }
        const long long s = std::llround(seconds);
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%lld:%02lld:%02lld", s/3600, (s/60)%60, s%60);
        return word(buf, false);
    }
};

} // End namespace Foam

#endif
