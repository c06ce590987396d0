#include "meanPressureGradient.H"
#include "fvc.H"

const Foam::Enum<Foam::meanPressureGradient::driveType>
Foam::meanPressureGradient::driveNames
({
    { driveType::none, "none" },
    { driveType::fixed, "fixed" },
    { driveType::mixtureWeight, "mixtureWeight" },
});


Foam::meanPressureGradient::meanPressureGradient
(
    const couplingControl& control,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    type_(driveType::none),
    formulationA_(control.formulation() == couplingControl::formulationType::A),
    rhoFluid_(control.rhoFluid()),
    gradient_(Zero),
    target_(Zero),
    hasTarget_(false),
    force_(Zero)
{
    if (!control.found("meanPressureGradient")) return;
    const dictionary& dict = control.subDict("meanPressureGradient");
    type_ = driveNames.get("type", dict);
    if (type_ == driveType::fixed)
    {
        gradient_ = dict.get<vector>("gradient");
    }
    if (!active()) return;

    // Formulation A puts -eps grad(p) on the fluid and -V grad(p) on the
    // particles: the mean part would have to reach both, and the particles'
    // side samples p only
    if (formulationA_)
    {
        FatalIOErrorInFunction(dict)
            << "meanPressureGradient (type " << driveNames[type_] << ") needs"
            << " 'formulation B' in " << control.objectPath() << ": in"
            << " formulation A the particles would have to feel the mean"
            << " gradient through pressureGradient, which samples the periodic"
            << " p only" << exit(FatalIOError);
    }

    // The particles would feel only the periodic part of p
    const dictionary& forces = control.subDict("forceModels");
    for (const entry& e : forces)
    {
        if (e.isDict() && e.dict().get<word>("type") == "pressureGradient")
        {
            FatalIOErrorInFunction(dict)
                << "meanPressureGradient (type " << driveNames[type_]
                << "): forceModels/" << e.keyword() << " is pressureGradient,"
                << " which samples the periodic p only and misses this mean"
                << " gradient: give the particles their buoyancy by"
                << " 'archimedes' (formulation B)" << exit(FatalIOError);
        }
    }
    Info<< "Coupling: meanPressureGradient " << driveNames[type_];
    if (type_ == driveType::fixed) Info<< " " << gradient_ << " m/s^2";
    Info<< nl;
}


Foam::tmp<Foam::volVectorField> Foam::meanPressureGradient::force
(
    const volScalarField& eps,
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& Ksl,
    const volVectorField& KslUs,
    const volVectorField& fExplicit,
    const dimensionedVector& g
)
{
    tmp<volVectorField> tf
    (
        new volVectorField
        (
            IOobject("meanPressureGradientForce", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedVector(dimAcceleration, Zero)
        )
    );
    if (!active()) return tf;
    volVectorField& f = tf.ref();

    if (type_ == driveType::fixed)
    {
        force_ = -gradient_;
        f.primitiveFieldRef() = force_;
    }
    else
    {
        // Every other source of the fluid's momentum, summed: the viscous
        // and pressure terms are divergences, zero over a periodic box; the drive cancels the rest, and puts back what the
        // mean momentum drifted from its start value (first order)
        const scalarField& V = mesh_.V();
        const scalar sumV = gSum(V);
        const volVectorField gradP(fvc::grad(p));
        vector sources(Zero);
        vector momentum(Zero);
        forAll(V, c)
        {
            const scalar e = eps[c];
            sources += V[c]*
            (
                e*g.value() + KslUs[c] + fExplicit[c] - Ksl[c]*U[c]
              - gradP[c]
            );
            momentum += V[c]*e*U[c];
        }
        reduce(sources, sumOp<vector>());
        reduce(momentum, sumOp<vector>());
        if (!hasTarget_)
        {
            target_ = momentum;
            hasTarget_ = true;
        }
        const scalar dt = mesh_.time().deltaTValue();
        force_ = (-sources + (target_ - momentum)/dt)/sumV;
        f.primitiveFieldRef() = force_;
    }
    f.correctBoundaryConditions();
    Info<< "Mean pressure gradient: " << gradP() << " Pa/m (fluid force "
        << force_ << " m/s^2)" << nl;
    return tf;
}
