#include "particleCloud.H"
#include "mathematicalConstants.H"
#include "clockTime.H"
#include "syncTools.H"

namespace
{
    // A kernel's margin is kept a hair inside the distance it was found
    // for, so that a move of exactly the margin (round-off in the face
    // distances) rebuilds
    constexpr Foam::scalar marginShrink = 1e-9;

    // What the neighbouring ranks put on their side of the processor faces
    // (kernel parts in this rank's cells) added to the cells on this side,
    // divided by the cell's volume when V is given; collective
    template<class Type>
    void addFromAcross
    (
        const Foam::polyMesh& mesh,
        Foam::List<Type>& faceBuffer,
        Foam::UList<Type>& cells,
        const Foam::scalarField* V
    )
    {
        Foam::syncTools::swapBoundaryFaceList(mesh, faceBuffer);
        const Foam::labelUList& own = mesh.faceOwner();
        const Foam::label start = mesh.nInternalFaces();
        forAll(faceBuffer, bf)
        {
            const Foam::label c = own[start + bf];
            cells[c] += V ? faceBuffer[bf]/(*V)[c] : faceBuffer[bf];
        }
    }
}

Foam::particleCloud::particleCloud
(
    const fvMesh& mesh,
    const couplingControl& control
)
:
    mesh_(mesh),
    control_(control),
    g_(control.g().value()),
    engine_(control, mesh),
    locate_(locateModel::New(control, mesh)),
    voidFraction_(voidFractionModel::New(control, mesh, locate_())),
    smoothing_(smoothingModel::New(control, mesh)),
    forces_(),
    exchange_(locate_->localBox()),
    cache_(),
    reuseKernels_(control.getOrDefault<bool>("reuseKernels", true)),
    needs_(0),
    derivatives_(mesh),
    apparentMass_(false),
    nOwnHeld_(0),
    gathered_(false),
    anyRemote_(false),
    nHeld_(0),
    volumeError_(0),
    clippedFraction_(0),
    momentumError_(Zero),
    exchangedForce_(Zero),
    nFloored_(0),
    nMisfits_(0),
    nRebuilt_(0),
    timers_(),
    smoothingTime_(0),
    demSteps_(0),
    diagnostics_(mesh.time())
{
    // The fluid mesh and the DEM must wrap along the same axes with the
    // same period (a dry scene has no coupling to agree with)
    if (!control.dry())
    {
        FixedList<bool, 3> demPeriodic;
        FixedList<scalar, 3> lo, hi;
        engine_.box(demPeriodic, lo, hi);
        locate_->periodic().checkDem(demPeriodic, lo, hi, engine_.inputFile());
    }

    // A scene models only what it names: no entry, no force
    const dictionary& fDict = control.subDict("forceModels");
    for (const entry& e : fDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(fDict)
                << "forceModels: entry " << e.keyword()
                << " must be a dictionary with a 'type'" << exit(FatalIOError);
        }
        forces_.append(forceModel::New(e.keyword(), e.dict(), control, g_));
        needs_ |= forces_.last().needs();
        apparentMass_ = apparentMass_ || forces_.last().addsApparentMass();
    }
    if (forces_.empty())
    {
        Info<< "Coupling: no force models: the fluid exerts no force" << nl;
    }
}


void Foam::particleCloud::gather(volScalarField& eps)
{
    clockTime clock;
    const int n = engine_.nLocal();
    const scalar dtc = control_.couplingInterval();
    cache_.align(n, [this](const label i) { return engine_.tag(i); });

    // One pass over the atoms: read them, and locate them. A particle
    // within its margin keeps its cell and kernel; the others walk from
    // their previous cell, or are searched for when lost. What lies in this
    // rank's cells goes straight to held_, the rest (misfits) to the
    // exchange
    held_.clear();
    heldOwnIndex_.clear();
    heldReuse_.clear();
    misfits_.clear();
    misfitIndex_.clear();
    label lastCell = -1;
    const bool filter = control_.anyUncoupled();
    const periodicBox& periodic = locate_->periodic();
    for (int i = 0; i < n; ++i)
    {
        // Atoms of an uncoupled type (fixed wall particles behind the mesh's
        // walls) neither feel nor change the fluid: their force stays zero
        if (filter && control_.uncoupled(engine_.type(i)))
        {
            cache_[i].cell = -1;
            continue;
        }
        // LIGGGHTS wraps an atom across a periodic face only at its next
        // neighbour-list rebuild: its image in the box is located
        const point x
        (
            periodic.wrap(point(engine_.x(i)[0], engine_.x(i)[1], engine_.x(i)[2]))
        );
        const vector v(engine_.v(i)[0], engine_.v(i)[1], engine_.v(i)[2]);
        const scalar r = engine_.radius(i);
        const scalar rho = engine_.density(i);
        if (!(r > 0) || !(rho > 0))
        {
            FatalErrorInFunction
                << "DEM particle id " << engine_.tag(i) << " has diameter "
                << 2*r << " and density " << rho << ": both must be"
                << " positive (check the LIGGGHTS input "
                << control_.demDict().get<fileName>("input") << ")"
                << exit(FatalError);
        }
        particleCache::entry& e = cache_[i];
        const vector a = e.hasVelocity ? (v - e.v)/dtc : vector(Zero);
        e.v = v;
        e.hasVelocity = true;

        const bool reuse =
            reuseKernels_ && e.kernelIndex >= 0 && e.r == r
         && magSqr(x - e.x0) < sqr(e.margin);
        if (!reuse)
        {
            // A particle new to this rank walks from the cell of the atom
            // before it (LIGGGHTS keeps atoms roughly in space order): a
            // walk of a few faces instead of an octree search per particle
            scalar margin = 0;
            const label hint = e.cell >= 0 ? e.cell : lastCell;
            e.cell = locate_->locate(x, hint, margin);
            if (e.cell >= 0) lastCell = e.cell;
            e.x0 = x;
            e.r = r;
            e.margin = margin;
        }
        particleExchange::particleData& to = (e.cell >= 0) ? held_ : misfits_;
        to.x.append(x);
        to.v.append(v);
        to.a.append(a);
        to.d.append(2*r);
        to.rho.append(rho);
        if (e.cell >= 0)
        {
            held_.cell.append(e.cell);
            heldOwnIndex_.append(i);
            heldReuse_.append(reuse);
        }
        else
        {
            e.kernelIndex = -1;
            misfitIndex_.append(i);
        }
    }
    timers_.add(stageTimers::locate, clock.timeIncrement());
    nOwnHeld_ = heldOwnIndex_.size();
    const labelUList& misfits = misfitIndex_;
    nMisfits_ = returnReduce(misfits.size(), sumOp<label>());

    const labelList found = exchange_.route
    (
        misfits, misfits_.x, misfits_.v, misfits_.a, misfits_.d,
        misfits_.rho, locate_(), held_
    );
    timers_.add(stageTimers::exchange, clock.timeIncrement());

    forAll(misfits, k)
    {
        if (found[k] == 0 && !control_.ignoreOutsideParticles())
        {
            const label i = misfits[k];
            FatalErrorInFunction
                << "DEM particle id " << engine_.tag(i) << " at "
                << misfits_.x[k]
                << " lies outside the fluid mesh (set ignoreOutsideParticles"
                << " true in constant/couplingProperties to skip such"
                << " particles, or remove them in the DEM)" << exit(FatalError);
        }
    }

    // Kernels (own particles may reuse last step's; guests never do) and
    // the void fraction
    previousKernel_.transfer(kernel_);
    label nRebuilt = 0;
    forAll(held_.x, i)
    {
        if (i < nOwnHeld_)
        {
            particleCache::entry& e = cache_[heldOwnIndex_[i]];
            if (heldReuse_[i])
            {
                kernel_.append(previousKernel_, e.kernelIndex);
            }
            else
            {
                const scalar m = voidFraction_->addParticle
                (
                    held_.x[i], 0.5*held_.d[i], held_.cell[i], kernel_
                );
                e.margin = (1 - marginShrink)*min(e.margin, m);
                ++nRebuilt;
            }
            e.kernelIndex = i;
        }
        else
        {
            voidFraction_->addParticle
            (
                held_.x[i], 0.5*held_.d[i], held_.cell[i], kernel_
            );
            ++nRebuilt;
        }
    }
    nRebuilt_ = returnReduce(nRebuilt, sumOp<label>());
    computeVoidFraction(eps);
    gathered_ = true;
    timers_.add(stageTimers::voidFraction, clock.timeIncrement());
}


void Foam::particleCloud::computeVoidFraction(volScalarField& eps)
{
    const scalarField& V = mesh_.V();
    scalarField solid(mesh_.nCells(), 0);
    scalar sumVp = 0;
    // Parts in the neighbouring ranks' cells, by processor face
    List<scalar> remoteSolid(mesh_.nBoundaryFaces(), scalar(0));
    bool remote = false;
    forAll(held_.x, i)
    {
        const scalar Vp =
            constant::mathematical::pi/6*Foam::pow3(held_.d[i]);
        sumVp += Vp;
        for (label k = kernel_.begin(i); k < kernel_.end(i); ++k)
        {
            const label c = kernel_.cell(k);
            if (particleKernel::isRemote(c))
            {
                remoteSolid[particleKernel::boundaryFace(c)] += kernel_.weight(k)*Vp;
                remote = true;
            }
            else
            {
                solid[c] += kernel_.weight(k)*Vp;
            }
        }
    }
    anyRemote_ = returnReduce(remote, orOp<bool>());
    if (anyRemote_)
    {
        addFromAcross<scalar>(mesh_, remoteSolid, solid, nullptr);
    }

    // The smoothing length counts in the largest particle diameter held
    if (smoothing_->active())
    {
        clockTime clock;
        scalar dMax = 0;
        forAll(held_.d, i)
        {
            dMax = max(dMax, held_.d[i]);
        }
        smoothing_->setDiameter(returnReduce(dMax, maxOp<scalar>()));
        solid /= V;
        smoothing_->smooth(solid);
        solid *= V;
        smoothingTime_ += clock.elapsedTime();
    }

    scalarField& e = eps.primitiveFieldRef();
    scalar sumSolid = 0;
    scalar clipped = 0;
    label nFloored = 0;
    forAll(e, c)
    {
        e[c] = 1 - solid[c]/V[c];
        sumSolid += (1 - e[c])*V[c];
        if (e[c] < control_.voidFractionFloor())
        {
            clipped += (control_.voidFractionFloor() - e[c])*V[c];
            e[c] = control_.voidFractionFloor();
            ++nFloored;
        }
    }
    eps.correctBoundaryConditions();

    reduce(sumVp, sumOp<scalar>());
    reduce(sumSolid, sumOp<scalar>());
    reduce(clipped, sumOp<scalar>());
    clippedFraction_ = sumVp > 0 ? clipped/sumVp : 0;
    nFloored_ = returnReduce(nFloored, sumOp<label>());
    volumeError_ = sumVp > 0 ? mag(sumVp - sumSolid)/sumVp : 0;
}


void Foam::particleCloud::computeForces
(
    const volScalarField& eps,
    const volVectorField& U,
    const volScalarField& p,
    volScalarField& Ksl,
    volVectorField& KslUs,
    volVectorField& fExplicit
)
{
    clockTime clock;
    const scalarField& V = mesh_.V();
    const scalar rhoF = control_.rhoFluid();
    const bool divideByEps =
        control_.formulation() == couplingControl::formulationType::B;

    // Only the fields a selected model reads are computed and sampled
    derivatives_.update(U, p, control_.nuFluid(), needs_);
    const vectorField* gradP =
        (needs_ & sampleGradP) ? &derivatives_.gradP() : nullptr;
    const vectorField* divTau =
        (needs_ & sampleDivTau) ? &derivatives_.divTau() : nullptr;
    const vectorField* DUDt =
        (needs_ & sampleDUDt) ? &derivatives_.DUDt() : nullptr;
    const vectorField* Uc = &U.primitiveField();

    // With smoothing and a solved fluid, the particles sample the smoothed
    // fluid fields and their deposits are smoothed: the operator is
    // self-adjoint (volume-weighted), so the momentum the particles gain is
    // still what the fluid loses. A prescribed fluid is sampled as given
    // (it is not disturbed by the particles), and nothing reads its deposits
    const bool smoothExchange =
        smoothing_->active() && control_.solveFluid();
    clockTime smoothClock;
    vectorField smoothU, smoothGradP, smoothDivTau, smoothDUDt;
    if (smoothExchange)
    {
        const auto smoothed = [this]
        (
            const vectorField*& f, vectorField& copy
        )
        {
            if (f)
            {
                copy = *f;
                smoothing_->smooth(copy);
                f = &copy;
            }
        };
        smoothed(Uc, smoothU);
        smoothed(gradP, smoothGradP);
        smoothed(divTau, smoothDivTau);
        smoothed(DUDt, smoothDUDt);
        smoothingTime_ += smoothClock.elapsedTime();
    }
    // The cells across processor faces, for the kernel parts there: the
    // neighbouring ranks' values of what the particles sample, and buffers
    // for what they deposit
    List<vector> nbrU, nbrGradP, nbrDivTau, nbrDUDt;
    List<scalar> nbrEps;
    const label nRemote = anyRemote_ ? mesh_.nBoundaryFaces() : 0;
    List<scalar> remoteK(nRemote, scalar(0));
    List<vector> remoteKU(nRemote, Zero), remoteFE(nRemote, Zero);
    if (anyRemote_)
    {
        syncTools::swapBoundaryCellList(mesh_, *Uc, nbrU);
        syncTools::swapBoundaryCellList(mesh_, eps.primitiveField(), nbrEps);
        if (gradP) syncTools::swapBoundaryCellList(mesh_, *gradP, nbrGradP);
        if (divTau) syncTools::swapBoundaryCellList(mesh_, *divTau, nbrDivTau);
        if (DUDt) syncTools::swapBoundaryCellList(mesh_, *DUDt, nbrDUDt);
    }

    scalarField& K = Ksl.primitiveFieldRef();
    vectorField& KU = KslUs.primitiveFieldRef();
    vectorField& fE = fExplicit.primitiveFieldRef();
    K = 0;
    KU = Zero;
    fE = Zero;

    heldForce_.setSize(held_.x.size());
    heldMass_.setSize(held_.x.size());
    vector sumParticle(Zero);
    forAll(held_.x, i)
    {
        // Sample the fluid with the particle's own kernel (adjoint of the
        // deposition below: what the particle gains the fluid loses)
        particleSample s;
        s.v = held_.v[i];
        s.a = held_.a[i];
        s.d = held_.d[i];
        s.rho = held_.rho[i];
        s.V = constant::mathematical::pi/6*Foam::pow3(s.d);
        s.Uf = Zero;
        s.gradP = Zero;
        s.divTau = Zero;
        s.DUDt = Zero;
        s.eps = 0;
        const label kb = kernel_.begin(i), ke = kernel_.end(i);
        for (label k = kb; k < ke; ++k)
        {
            const label c = kernel_.cell(k);
            const scalar w = kernel_.weight(k);
            if (particleKernel::isRemote(c))
            {
                const label bf = particleKernel::boundaryFace(c);
                s.Uf += w*nbrU[bf];
                s.eps += w*nbrEps[bf];
                if (gradP) s.gradP += w*nbrGradP[bf];
                if (divTau) s.divTau += w*nbrDivTau[bf];
                if (DUDt) s.DUDt += w*nbrDUDt[bf];
                continue;
            }
            s.Uf += w*(*Uc)[c];
            s.eps += w*eps[c];
            if (gradP) s.gradP += w*(*gradP)[c];
            if (divTau) s.divTau += w*(*divTau)[c];
            if (DUDt) s.DUDt += w*(*DUDt)[c];
        }

        particleForce f;
        for (const forceModel& m : forces_)
        {
            m.add(s, f);
        }
        // Formulation B: the fluid equation has -grad(p), not -eps grad(p);
        // the drag it exchanges is the A-drag over eps (Zhou et al. 2010)
        if (divideByEps) f.beta /= s.eps;

        heldForce_[i] = f.beta*(s.Uf - s.v) + f.explicitForce;
        heldMass_[i] = f.addedMass;
        // The part exchanged with the fluid (the pressure force of
        // formulation A is carried by the fluid's own -eps grad(p))
        sumParticle += f.beta*(s.Uf - s.v) - f.fluidReaction;

        for (label k = kb; k < ke; ++k)
        {
            const label c = kernel_.cell(k);
            if (particleKernel::isRemote(c))
            {
                // divided by the cell's volume on the rank that holds it
                const label bf = particleKernel::boundaryFace(c);
                const scalar w = kernel_.weight(k)/rhoF;
                remoteK[bf] += w*f.beta;
                remoteKU[bf] += w*f.beta*s.v;
                remoteFE[bf] += w*f.fluidReaction;
                continue;
            }
            const scalar w = kernel_.weight(k)/(rhoF*V[c]);
            K[c] += w*f.beta;
            KU[c] += w*f.beta*s.v;
            fE[c] += w*f.fluidReaction;
        }
    }
    if (anyRemote_)
    {
        addFromAcross<scalar>(mesh_, remoteK, K, &V);
        addFromAcross<vector>(mesh_, remoteKU, KU, &V);
        addFromAcross<vector>(mesh_, remoteFE, fE, &V);
    }
    if (smoothExchange)
    {
        smoothClock.timeIncrement();
        smoothing_->smooth(K);
        smoothing_->smooth(KU);
        smoothing_->smooth(fE);
        smoothingTime_ += smoothClock.timeIncrement();
    }
    timers_.add(stageTimers::forces, clock.timeIncrement());

    // Pairwise forces (lubrication): internal, no fluid reaction
    for (const forceModel& m : forces_)
    {
        if (m.pairwise())
        {
            m.addPairForces
            (
                held_.x, held_.v, held_.d, locate_->periodic(), heldForce_
            );
        }
    }
    timers_.add(stageTimers::pairs, clock.timeIncrement());

    Ksl.correctBoundaryConditions();
    KslUs.correctBoundaryConditions();
    fExplicit.correctBoundaryConditions();

    // Momentum check: what the fluid loses, evaluated with the same U
    vector sumFluid(Zero);
    forAll(K, c)
    {
        sumFluid += rhoF*V[c]*(-K[c]*U[c] + KU[c] + fE[c]);
    }
    reduce(sumParticle, sumOp<vector>());
    reduce(sumFluid, sumOp<vector>());
    const scalar scale = max(mag(sumParticle), VSMALL);
    momentumError_ = (sumParticle + sumFluid)/scale;
    exchangedForce_ = sumParticle;
    timers_.add(stageTimers::forces, clock.timeIncrement());
}


void Foam::particleCloud::giveForces()
{
    clockTime clock;
    const int n = engine_.nLocal();
    vectorField F(n, Zero);
    scalarField M(n, 0);
    for (label i = 0; i < nOwnHeld_; ++i)
    {
        F[heldOwnIndex_[i]] = heldForce_[i];
        M[heldOwnIndex_[i]] = heldMass_[i];
    }
    const label nGuests = heldForce_.size() - nOwnHeld_;
    exchange_.returnForces
    (
        SubList<vector>(heldForce_, nGuests, nOwnHeld_),
        SubList<scalar>(heldMass_, nGuests, nOwnHeld_),
        F,
        M
    );
    timers_.add(stageTimers::exchange, clock.timeIncrement());
    for (int i = 0; i < n; ++i)
    {
        double* f = engine_.force(i);
        f[0] = F[i].x();
        f[1] = F[i].y();
        f[2] = F[i].z();
        if (apparentMass_)
        {
            // The DEM integrates with the particle's own plus carried mass
            const scalar r = engine_.radius(i);
            engine_.rmass(i) =
                engine_.density(i)*4.0/3.0*constant::mathematical::pi*r*r*r + M[i];
        }
    }
}


void Foam::particleCloud::evolve
(
    volScalarField& eps,
    const volVectorField& U,
    const volScalarField& p,
    volScalarField& Ksl,
    volVectorField& KslUs,
    volVectorField& fExplicit
)
{
    timers_.newStep();

    // Dry: the DEM alone, as LIGGGHTS would run it by itself
    if (control_.dry())
    {
        clockTime clock;
        engine_.run(control_.demStepsPerCoupling());
        timers_.add(stageTimers::dem, clock.elapsedTime());
        demSteps_ += control_.demStepsPerCoupling();
        recordStep(eps);
        return;
    }

    // Frozen particles are gathered once; moving ones at every step
    if (control_.moveParticles() || !gathered_)
    {
        gather(eps);
    }
    else
    {
        // Keep eps constant in time (no spurious d(eps)/dt); nothing
        // routed, every kernel kept
        eps.primitiveFieldRef() = eps.oldTime().primitiveField();
        eps.correctBoundaryConditions();
        nMisfits_ = 0;
        nRebuilt_ = 0;
    }

    computeForces(eps, U, p, Ksl, KslUs, fExplicit);

    if (control_.moveParticles())
    {
        giveForces();
        clockTime clock;
        engine_.run(control_.demStepsPerCoupling());
        timers_.add(stageTimers::dem, clock.elapsedTime());
        demSteps_ += control_.demStepsPerCoupling();
    }
    recordStep(eps);
}


void Foam::particleCloud::recordStep(const volScalarField& eps)
{
    couplingDiagnostics::step s;
    s.time = mesh_.time().value();
    s.demAtoms = engine_.nGlobal();
    if (!control_.dry())
    {
        nHeld_ = nParticles();
        s.particles = nHeld_;
        s.misfits = nMisfits_;
        s.reused = nHeld_ - nRebuilt_;
        s.force = exchangedForce_;
        s.epsMin = gMin(eps.primitiveField());
        s.epsMax = gMax(eps.primitiveField());
        s.volumeError = volumeError_;
        s.momentumError = mag(momentumError_);
        s.flooredCells = nFloored_;
        s.clippedFraction = clippedFraction_;
    }
    diagnostics_.setStep(s);
}


Foam::scalar Foam::particleCloud::apparentMassCoefficient() const
{
    scalar Ca = 0;
    for (const forceModel& m : forces_)
    {
        Ca += m.apparentMassCoefficient();
    }
    return Ca;
}


void Foam::particleCloud::write()
{
    if (mesh_.time().writeTime())
    {
        checkpoint();
    }
    if (diagnostics_.pending() && control_.intervalEnd(mesh_.time()))
    {
        diagnostics_.writeStep(timers_);
    }
}


void Foam::particleCloud::checkpoint()
{
    const Time& runTime = mesh_.time();
    const word t(runTime.timeName());
    engine_.checkpoint(liggghtsEngine::checkpointFile(t));

    // Every rank has written its fields and the DEM its file: mark complete
    returnReduce(true, andOp<bool>());
    if (Pstream::master())
    {
        OFstream os(runTime.globalPath()/liggghtsEngine::checkpointMarker(t));
        os  << "time " << t << nl
            << "demAtoms " << engine_.nGlobal() << nl;
    }
}


Foam::label Foam::particleCloud::nParticles() const
{
    return returnReduce(held_.x.size(), sumOp<label>());
}


void Foam::particleCloud::report() const
{
    if (control_.dry())
    {
        Info<< "DEM: atoms " << engine_.nGlobal() << ", time DEM "
            << timers_.last(stageTimers::dem) << " s" << nl;
        return;
    }
    Info<< "Coupling: particles " << nHeld_
        << " of DEM atoms " << engine_.nGlobal()
        << " (misfits routed " << nMisfits_ << ", kernels rebuilt "
        << nRebuilt_ << ")"
        << ", volume error " << volumeError_
        << ", momentum error " << mag(momentumError_)
        << ", exchanged force " << exchangedForce_ << " N"
        << ", floored cells " << nFloored_
        << " (clipped " << clippedFraction_ << " of the particle volume)"
        << ", time locate " << timers_.last(stageTimers::locate)
        << " s, exchange " << timers_.last(stageTimers::exchange)
        << " s, void fraction " << timers_.last(stageTimers::voidFraction)
        << " s, forces " << timers_.last(stageTimers::forces)
        << " s, pairs " << timers_.last(stageTimers::pairs)
        << " s, DEM " << timers_.last(stageTimers::dem) << " s" << nl;
}


void Foam::particleCloud::summary(const scalar wallTime)
{
    // Rank 0's times (the slowest rank sets the pace; ranks differ little
    // when the decompositions are aligned)
    Info<< nl << "Timing summary (wall " << wallTime << " s):" << nl;
    for (label s = 0; s < stageTimers::nStages; ++s)
    {
        const stageTimers::stage st = static_cast<stageTimers::stage>(s);
        Info<< "    " << stageTimers::name(st) << ": " << timers_.total(st)
            << " s (" << 100*timers_.total(st)/max(wallTime, VSMALL) << " %)" << nl;
    }
    if (smoothing_->active())
    {
        Info<< "    smoothing (part of void fraction and forces): "
            << smoothingTime_ << " s ("
            << 100*smoothingTime_/max(wallTime, VSMALL) << " %)" << nl;
    }
    Info<< "    coupling (locate, exchange, void fraction, forces, pairs, checks): "
        << timers_.couplingTotal() << " s ("
        << 100*timers_.couplingTotal()/max(wallTime, VSMALL) << " %)" << nl
        << "    DEM throughput: " << demSteps_*scalar(engine_.nGlobal())
           /max(timers_.total(stageTimers::dem), VSMALL)
        << " particle-steps/s" << nl << endl;

    couplingDiagnostics::summary s;
    s.wallTime = wallTime;
    s.demSteps = demSteps_;
    s.demAtoms = engine_.nGlobal();
    s.smoothing = smoothing_->active() ? smoothingTime_ : -1;
    diagnostics_.writeSummary(timers_, s);
    Info<< "Coupling diagnostics: " << diagnostics_.path()/"coupling.dat"
        << ", " << diagnostics_.path()/"timing.json" << nl << endl;
}
