/*---------------------------------------------------------------------------*\
Class
    Foam::progressMeter

Description
    The time left of a run from its recent rate: simulated seconds per wall
    second over the last 5 % of the wall time so far (at least the last 30 s).
    The cost of a step changes as the bed fills or drains, so a whole-run
    average lags behind it. Times are written h:mm:ss.
\*---------------------------------------------------------------------------*/

#ifndef progressMeter_H
#define progressMeter_H

#include "scalar.H"
#include "word.H"

#include <cmath>
#include <cstdio>
#include <deque>
#include <utility>

namespace Foam
{

class progressMeter
{
    const scalar tEnd_;

    //- (wall, simulated) time samples, oldest first, back to one window
    std::deque<std::pair<scalar, scalar>> samples_;

public:

    static constexpr scalar windowFraction = 0.05;
    static constexpr scalar minWindow = 30;

    progressMeter(const scalar tStart, const scalar tEnd)
    :
        tEnd_(tEnd)
    {
        samples_.emplace_back(0, tStart);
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
        if (!(seconds >= 0) || seconds > 1e12)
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
