/*---------------------------------------------------------------------------*\
    libcoupling: particleCloud

    The coupling step between the fluid solver and the DEM, in the order of
    one coupling interval:
      gather   owned atoms from LIGGGHTS, locate them (locateModel), route
               misfits to the rank owning their cell (particleExchange),
               build each particle's kernel (voidFractionModel) -> eps,
               spread over a physical length (smoothingModel; none by default)
      forces   sample the fluid at each particle with its kernel, sum the
               force models, deposit the implicit drag coefficient Ksl,
               Ksl*Us and the explicit reactions on the cells (samples and
               deposits through the same smoothing when the fluid is solved)
      give     forces back to LIGGGHTS's couple/cfd/force array
      run      advance the DEM by one coupling interval
    The modes of couplingControl decide which of these run.
\*---------------------------------------------------------------------------*/

#ifndef particleCloud_H
#define particleCloud_H

#include "fvCFD.H"
#include "couplingControl.H"
#include "liggghtsEngine.H"
#include "locateModel.H"
#include "voidFractionModel.H"
#include "smoothingModel.H"
#include "forceModel.H"
#include "fluidDerivatives.H"
#include "particleKernel.H"
#include "particleExchange.H"
#include "particleCache.H"
#include "Map.H"
#include "stageTimers.H"
#include "couplingDiagnostics.H"

namespace Foam
{

class particleCloud
{
    const fvMesh& mesh_;
    const couplingControl& control_;
    const vector g_;

    liggghtsEngine engine_;
    autoPtr<locateModel> locate_;
    autoPtr<voidFractionModel> voidFraction_;

    //- Spreads deposits and samples over a physical length (none: off)
    autoPtr<smoothingModel> smoothing_;
    PtrList<forceModel> forces_;
    particleExchange exchange_;

    //- Each atom's (by id) velocity, cell and kernel from the last step
    particleCache cache_;

    //- Reuse cells and kernels of particles that stayed within their
    //  margins (couplingProperties 'reuseKernels', default true; false
    //  rebuilds everything at every step, for checks)
    bool reuseKernels_;

    //- Optional fluid fields the force models read (sampleField bits)
    unsigned needs_;

    //- grad(p), div(tau), DU/Dt for the models that read them
    fluidDerivatives derivatives_;

    //- Does a model give particles an apparent (added) mass?
    bool apparentMass_;

    // Particles held this step: this rank's own located atoms, then guests
    particleExchange::particleData held_;
    DynamicList<label> heldOwnIndex_;   //!< LIGGGHTS local index (own only)
    DynamicList<bool> heldReuse_;       //!< kernel reused (own only)
    particleExchange::particleData misfits_;    //!< own, outside own cells
    DynamicList<label> misfitIndex_;    //!< their LIGGGHTS local index
    label nOwnHeld_;
    particleKernel kernel_;
    particleKernel previousKernel_;
    DynamicList<vector> heldForce_;
    DynamicList<scalar> heldMass_;
    bool gathered_;
    //- Does any rank's kernel reach across a processor face this step?
    bool anyRemote_;

    // Diagnostics of the last step
    label nHeld_;                //!< particles located (global)
    scalar volumeError_;
    scalar clippedFraction_;     //!< particle volume the floor removed, relative
    vector momentumError_;
    vector exchangedForce_;      //!< total force the fluid exerts on the particles [N]
    label nFloored_;
    label nMisfits_;
    label nRebuilt_;             //!< kernels built (not reused) this step
    stageTimers timers_;
    scalar smoothingTime_;       //!< part of the void fraction and forces stages
    label demSteps_;

    //- The table of every coupling step and the run's timing summary
    couplingDiagnostics diagnostics_;

    //- Hand the step just made to the diagnostics
    void recordStep(const volScalarField& eps);

    void gather(volScalarField& eps);
    void computeVoidFraction(volScalarField& eps);
    void computeForces
    (
        const volScalarField& eps,
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& Ksl,
        volVectorField& KslUs,
        volVectorField& fExplicit
    );
    void giveForces();

public:

    particleCloud(const fvMesh& mesh, const couplingControl& control);

    //- One coupling step (see above); updates eps and the exchange fields
    void evolve
    (
        volScalarField& eps,
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& Ksl,
        volVectorField& KslUs,
        volVectorField& fExplicit
    );

    //- Global number of particles held (= DEM atoms inside the mesh)
    label nParticles() const;

    liggghtsEngine& engine() { return engine_; }
    const liggghtsEngine& engine() const { return engine_; }

    const couplingControl& control() const { return control_; }

    //- The smallest apparent-mass coefficient C_a of the force models
    //  (the sum over the models that add one; 0: none)
    scalar apparentMassCoefficient() const;

    //- At a write time: the DEM checkpoint of the same instant, then the
    //  marker that says this time's checkpoint (fluid and DEM) is complete
    void checkpoint();

    //- At the end of every CFD step, after the fluid's fields are written:
    //  the checkpoint at a write time, the diagnostics row of a coupling
    //  interval that ends
    void write();

    //- One line of diagnostics for the log
    void report() const;

    //- The run's stage timers (the solver adds its fluid solve)
    stageTimers& timers() { return timers_; }

    //- Where the time went, at the end of a run: in the log and in the
    //  diagnostics' timing summary
    void summary(const scalar wallTime);
};

} // End namespace Foam

#endif
