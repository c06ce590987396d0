/*---------------------------------------------------------------------------*\
    libcoupling: fluidDerivatives

    The cell fields of the fluid that force models sample besides U and eps:
    grad(p) (pressureGradient), div(tau) = nu laplacian(U) (viscousStress)
    and DU/Dt = ddt(U) + (U & grad(U)) (addedMass), once per coupling step.

    With the schemes most cases use (gradients Gauss linear, laplacian Gauss
    linear corrected or uncorrected, ddt Euler, a static mesh) they are
    computed in two passes over the faces with OpenFOAM's own discretisation,
    term for term: grad(U) is computed once and serves both DU/Dt and the
    laplacian's non-orthogonal correction, where fvc's operators build ten
    temporary fields for the same. Any other scheme selects fvc itself, so
    fvSchemes is always obeyed.
\*---------------------------------------------------------------------------*/

#ifndef fluidDerivatives_H
#define fluidDerivatives_H

#include "fvCFD.H"

namespace Foam
{

class fluidDerivatives
{
    const fvMesh& mesh_;

    //- Whether the fused passes reproduce the case's schemes (decided at
    //  the first update, from the field names), and why not if not
    bool decided_;
    bool fused_;
    bool correctLaplacian_;
    string reason_;

    vectorField gradP_;
    vectorField divTau_;
    vectorField DUDt_;

    //- grad(U) with processor/cyclic values (for the correction's faces)
    autoPtr<volTensorField> gradU_;

    void decide
    (
        const volVectorField& U,
        const volScalarField& p,
        const unsigned needs
    );

    //- Gauss linear gradient of vf (internal cells)
    template<class Type>
    void gaussLinearGrad
    (
        const GeometricField<Type, fvPatchField, volMesh>& vf,
        Field<typename outerProduct<vector, Type>::type>& grad
    ) const;

    void fusedLaplacian(const volVectorField& U, const scalar nu);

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

    //- Which path computes them (for the log)
    string description() const;
};

} // End namespace Foam

#endif
