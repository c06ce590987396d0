/*---------------------------------------------------------------------------*\
    libcoupling: fluidDerivatives

    The cell fields of the fluid that force models sample besides U and eps:
    grad(p) (pressureGradient), div(tau) = nu laplacian(U) (viscousStress)
    and DU/Dt = ddt(U) + (U & grad(U)) (addedMass), once per coupling step,
    by OpenFOAM's fvc operators with the case's fvSchemes.
\*---------------------------------------------------------------------------*/

#ifndef fluidDerivatives_H
#define fluidDerivatives_H

#include "fvCFD.H"

namespace Foam
{

class fluidDerivatives
{
    //- Whether update has run (the log names the fields once)
    bool reported_;

    vectorField gradP_;
    vectorField divTau_;
    vectorField DUDt_;

public:

    explicit fluidDerivatives(const fvMesh& mesh);

    //- Compute the fields the bits of needs (sampleField) ask for
    void update
    (
        const volVectorField& U,
        const volScalarField& p,
        const scalar nu,
        const unsigned needs
    );

    const vectorField& gradP() const { return gradP_; }
    const vectorField& divTau() const { return divTau_; }
    const vectorField& DUDt() const { return DUDt_; }

    //- What computes them (for the log)
    string description() const;
};

} // End namespace Foam

#endif
