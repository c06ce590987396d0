/*---------------------------------------------------------------------------*\
    libcoupling: stageTimers

    Wall time of each stage of the coupled run, for the last coupling step
    and summed over the run, so that every log ends with where the time went.
\*---------------------------------------------------------------------------*/

#ifndef stageTimers_H
#define stageTimers_H

#include "FixedList.H"
#include "scalar.H"
#include "word.H"
#include "clockTime.H"

namespace Foam
{

class stageTimers
{
public:

    enum stage
    {
        dem, locate, exchange, voidFraction, forces, pairs, checks, fluid,
        nStages
    };

    static const char* name(const stage s)
    {
        static const char* names[nStages] =
        {
            "DEM", "locate", "exchange", "void fraction", "forces", "lubrication pairs",
            "checks", "fluid solve"
        };
        return names[s];
    }

    //- One word per stage (the columns of the diagnostics table)
    static const char* key(const stage s)
    {
        static const char* keys[nStages] =
        {
            "DEM", "locate", "exchange", "voidFraction", "forces", "pairs",
            "checks", "fluid"
        };
        return keys[s];
    }

    //- Adds the wall time of its own life to a stage
    class scope
    {
        stageTimers& timers_;
        const stage stage_;
        clockTime clock_;

    public:

        scope(stageTimers& timers, const stage s)
        :
            timers_(timers),
            stage_(s),
            clock_()
        {}

        ~scope() { timers_.add(stage_, clock_.elapsedTime()); }

        scope(const scope&) = delete;
        void operator=(const scope&) = delete;
    };

private:

    FixedList<scalar, nStages> last_;
    FixedList<scalar, nStages> total_;

public:

    stageTimers() : last_(Zero), total_(Zero) {}

    void add(const stage s, const scalar seconds)
    {
        last_[s] += seconds;
        total_[s] += seconds;
    }

    //- Forget the last step's values (totals are kept)
    void newStep() { last_ = Zero; }

    scalar last(const stage s) const { return last_[s]; }
    scalar total(const stage s) const { return total_[s]; }

    //- Every stage of the last step, and of the run
    const FixedList<scalar, nStages>& last() const { return last_; }
    const FixedList<scalar, nStages>& total() const { return total_; }

    //- Coupling overhead: locate, exchange, void fraction, forces, pairs and
    //  checks (the report line, the stability checks and the fluid's
    //  void-fraction limiter of the solver)
    scalar couplingTotal() const
    {
        return total_[locate] + total_[exchange] + total_[voidFraction]
             + total_[forces] + total_[pairs] + total_[checks];
    }
};

} // End namespace Foam

#endif
