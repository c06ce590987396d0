/*---------------------------------------------------------------------------*\
    libcoupling: diffusionSmoothing ('diffusion')

    Diffusion-based coarse graining (Sun & Xiao 2015): a field f deposited
    by the kernels is taken as the initial value of
        df/dtau = laplacian(f),   zero gradient at the domain's boundaries,
    integrated to the pseudo-time T = b^2/4 in 'steps' implicit Euler steps,
    b = bandwidth x the largest particle diameter. On an unbounded domain one
    particle's share becomes a Gaussian of standard deviation b/sqrt(2) per
    axis, whatever the cells; implicit steps keep it stable for any cell
    size. One step alone leaves a kernel singular at the particle (the
    screened-Poisson Green's function), hence several.

    The laplacian is assembled without its non-orthogonal correction: the
    matrix is then symmetric, so the operator is self-adjoint in the
    volume-weighted inner product (sampling with it is the adjoint of
    depositing with it, to the solver's tolerance), and its columns sum to
    the volumes over the pseudo-time step, so that sum(V f) is kept; what the
    inexact solve loses of it is put back in proportion to |f| (round-off).
    Processor patches couple the ranks as in any OpenFOAM solve.

    smoothing
    {
        model       diffusion;
        bandwidth   3;        // b in particle diameters (> 0)
        steps       4;        // implicit steps over T (>= 1; default 4)
        solver      { solver PCG; preconditioner DIC; tolerance 1e-10; }
    }
\*---------------------------------------------------------------------------*/

#ifndef diffusionSmoothing_H
#define diffusionSmoothing_H

#include "smoothingModel.H"
#include "volFields.H"
#include "fvMatrices.H"

namespace Foam
{

class diffusionSmoothing
:
    public smoothingModel
{
    //- Bandwidth in particle diameters
    scalar bandwidth_;

    //- Implicit steps over the pseudo-time
    label nSteps_;

    //- Controls of the linear solver (one solve per step and component)
    dictionary solverDict_;

    //- Pseudo-time b^2/4 of this step [m^2] (0: no particles yet)
    scalar T_;

    //- The field solved for: zero gradient on the domain's patches,
    //  coupled across processor (and other constraint) patches
    mutable volScalarField psi_;

    //- V/dtau - laplacian, for the dtau it was built for
    mutable autoPtr<fvScalarMatrix> matrix_;
    mutable scalar matrixDTau_;
    mutable lduInterfaceFieldPtrsList interfaces_;

    //- Warn once when the solver stops short of its tolerance
    mutable bool warned_;

    void buildMatrix(const scalar dTau) const;

public:

    TypeName("diffusion");

    diffusionSmoothing(const dictionary& dict, const fvMesh& mesh);

    using smoothingModel::smooth;

    bool active() const override { return true; }

    void setDiameter(const scalar d) override;

    void smooth(scalarField& f) const override;

    word description() const override;
};

} // End namespace Foam

#endif
