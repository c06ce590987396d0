/*---------------------------------------------------------------------------*\
Application
    forceModelTable

Description
    Test application: evaluates every force model of the case's
    constant/couplingProperties for the samples of system/forceSamples
    (one per line: eps |Uf - v| d rho_p; particle at rest, flow along x) and
    prints, per sample and model, beta, the explicit x-force and the added
    mass. No mesh, no DEM: the compiled models alone, for reference tables.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "couplingControl.H"
#include "forceModel.H"
#include "mathematicalConstants.H"
#include <cstdio>

int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"

    couplingControl control(runTime);
    const vector g(0, 0, -9.81);

    PtrList<forceModel> models;
    const dictionary& fDict = control.subDict("forceModels");
    for (const entry& e : fDict)
    {
        models.append(forceModel::New(e.keyword(), e.dict(), control, g));
    }

    IOdictionary samplesDict
    (
        IOobject("forceSamples", runTime.system(), runTime, IOobject::MUST_READ)
    );
    const List<FixedList<scalar, 4>> samples(samplesDict.lookup("samples"));

    forAll(samples, k)
    {
        particleSample s;
        s.eps = samples[k][0];
        s.v = Zero;
        s.a = Zero;
        s.Uf = vector(samples[k][1], 0, 0);
        s.d = samples[k][2];
        s.rho = samples[k][3];
        s.V = constant::mathematical::pi/6*pow3(s.d);
        s.gradP = Zero;
        s.divTau = Zero;
        s.DUDt = Zero;
        for (const forceModel& m : models)
        {
            particleForce f;
            m.add(s, f);
            // Full precision for the reference comparisons
            std::printf
            (
                "sample %d model %s beta %.17g Fx %.17g Fz %.17g addedMass %.17g\n",
                int(k), m.name().c_str(), f.beta, f.explicitForce.x(),
                f.explicitForce.z(), f.addedMass
            );
        }
    }
    Info<< "End" << endl;
    return 0;
}
