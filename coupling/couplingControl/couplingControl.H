/*---------------------------------------------------------------------------*\
    libcoupling: couplingControl

    Reads constant/couplingProperties once (the one place it is read) and holds
    the settings every other part of the coupling needs: the mode, the
    formulation, the void-fraction floor, the coupling interval, the DEM time
    step; and the case's fluid properties (transportProperties) and gravity
    (constant/g), read here once for the solver and the library alike.
    Checks them on construction so that a bad dictionary is a clear
    FatalIOError naming the file and the key.
\*---------------------------------------------------------------------------*/

#ifndef couplingControl_H
#define couplingControl_H

#include "IOdictionary.H"
#include "Enum.H"
#include "Time.H"
#include "uniformDimensionedFields.H"

namespace Foam
{

class couplingControl
:
    public IOdictionary
{
public:

    //- How fluid and particles interact
    enum class couplingMode
    {
        coupled,            //!< two-way: DEM advances, fluid solved
        frozenParticles,    //!< particles fixed in place, fluid solved
        prescribedFluid,    //!< fluid field given, particles feel it (one-way)
        dry                 //!< DEM alone: no fluid, no coupling work at all
    };

    //- Momentum-equation formulation (Zhou et al. 2010)
    enum class formulationType
    {
        A,      //!< shared pressure: -eps grad(p) on the fluid, -V_p grad(p) on particles
        B       //!< pressure in the fluid only: -grad(p), buoyancy on particles
    };

    static const Enum<couplingMode> couplingModeNames;
    static const Enum<formulationType> formulationNames;

private:

    couplingMode mode_;
    formulationType formulation_;
    scalar voidFractionFloor_;
    scalar demTimeStep_;
    label demStepsPerCoupling_;
    label cfdStepsPerCoupling_;
    scalar rhoFluid_;
    scalar nuFluid_;
    bool ignoreOutsideParticles_;
    labelHashSet uncoupledTypes_;
    scalar maxVoidFractionChange_;
    scalar maxCourant_;
    scalar maxIntervalToResponseTime_;

    //- Gravity (constant/g)
    uniformDimensionedVectorField g_;

public:

    //- Read constant/couplingProperties and transportProperties of the case
    couplingControl(const Time& runTime);

    couplingMode mode() const { return mode_; }
    formulationType formulation() const { return formulation_; }
    bool solveFluid() const
    {
        return mode_ == couplingMode::coupled
            || mode_ == couplingMode::frozenParticles;
    }
    bool dry() const { return mode_ == couplingMode::dry; }
    bool moveParticles() const { return mode_ != couplingMode::frozenParticles; }

    scalar voidFractionFloor() const { return voidFractionFloor_; }
    scalar demTimeStep() const { return demTimeStep_; }
    label demStepsPerCoupling() const { return demStepsPerCoupling_; }
    scalar couplingInterval() const { return demTimeStep_*demStepsPerCoupling_; }
    label cfdStepsPerCoupling() const { return cfdStepsPerCoupling_; }
    scalar rhoFluid() const { return rhoFluid_; }
    scalar nuFluid() const { return nuFluid_; }

    //- Kinematic viscosity of the fluid (0 in a dry scene without one)
    dimensionedScalar nu() const
    {
        return dimensionedScalar("nu", dimViscosity, nuFluid_);
    }

    //- Gravity of the case
    const uniformDimensionedVectorField& g() const { return g_; }
    bool ignoreOutsideParticles() const { return ignoreOutsideParticles_; }

    //- Is a DEM atom of this LIGGGHTS type left out of the coupling? (fixed
    //  wall particles behind the fluid mesh's walls: dem.uncoupledTypes)
    bool uncoupled(const label atomType) const
    {
        return uncoupledTypes_.found(atomType);
    }
    bool anyUncoupled() const { return !uncoupledTypes_.empty(); }

    //- Largest change of the fluid's void fraction in one CFD step (the
    //  fluid's eps follows the particles' at this bounded rate; 1: no limit)
    scalar maxVoidFractionChange() const { return maxVoidFractionChange_; }

    //- Largest fluid Courant number before the run is stopped with an error
    scalar maxCourant() const { return maxCourant_; }

    //- Largest coupling interval over particle response time (m_p + m_a)/beta
    //  before the run is stopped (the DEM integrates the drag explicitly
    //  over the interval: unstable above 2)
    scalar maxIntervalToResponseTime() const
    {
        return maxIntervalToResponseTime_;
    }

    //- Is this CFD time step a coupling step?
    bool couplingStep(const Time& runTime) const;

    //- Is this CFD time step the last of its coupling interval?
    bool intervalEnd(const Time& runTime) const;

    //- Sub-dictionary of the DEM engine
    const dictionary& demDict() const { return subDict("dem"); }
};

} // End namespace Foam

#endif
