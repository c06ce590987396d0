/*---------------------------------------------------------------------------*\
    libcoupling: forceModel (run-time selectable: each entry of
    couplingProperties 'forceModels' is a dictionary with 'type')

    One fluid force on a particle. Drag laws return the implicit
    coefficient beta (F = beta (Uf - v), exchanged semi-implicitly with the
    fluid); other forces an explicit force, and whether its reaction belongs
    in the fluid's momentum equation (it does not where the fluid equation
    already carries it, as -eps grad(p) does for the pressure force in
    formulation A). Pairwise forces (lubrication) act between particles
    instead, through addPairForces.
\*---------------------------------------------------------------------------*/

#ifndef forceModel_H
#define forceModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "couplingControl.H"
#include "particleSample.H"
#include "pointField.H"
#include "periodicBox.H"
#include "scalarField.H"

namespace Foam
{

class forceModel
{
protected:

    const word name_;
    const couplingControl& control_;
    const vector g_;

public:

    TypeName("forceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        forceModel,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const couplingControl& control,
            const vector& g
        ),
        (name, dict, control, g)
    );

    forceModel
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    )
    :
        name_(name),
        control_(control),
        g_(g)
    {}

    virtual ~forceModel() = default;

    static autoPtr<forceModel> New
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    //- Add this force on one particle
    virtual void add(const particleSample& s, particleForce& f) const = 0;

    //- Which optional fluid fields (sampleField bits) this model reads
    virtual unsigned needs() const { return 0; }

    //- A force between particle pairs rather than on single particles?
    virtual bool pairwise() const { return false; }

    //- Does this model give the particle an apparent mass that the DEM
    //  integrates with (particleForce::addedMass)?
    virtual bool addsApparentMass() const { return false; }

    //- The smallest apparent-mass coefficient C_a it uses (m_a = C_a rho_f
    //  V_p): the particle response time's short-side estimate
    virtual scalar apparentMassCoefficient() const { return 0; }

    //- Add pair forces among the given particles (pairwise models only),
    //  pairs across the periodic faces of the box included
    virtual void addPairForces
    (
        const UList<point>& x,
        const UList<vector>& v,
        const UList<scalar>& d,
        const periodicBox& periodic,
        UList<vector>& F
    ) const
    {}

    virtual word description() const = 0;

    const word& name() const { return name_; }
};

} // End namespace Foam

#endif
