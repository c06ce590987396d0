/*---------------------------------------------------------------------------*\
    libcoupling: addedMassForce ('addedMass')

    Added (virtual) mass: F = C_a rho V_p (DU/Dt - dv/dt). The particle is
    given the apparent mass m_p + C_a rho V_p in the DEM (so the term is
    implicit in its own acceleration and stable for light particles) and
    is sent C_a rho V_p (DU/Dt - g), the weight of the carried mass removed;
    the fluid feels -C_a rho V_p (DU/Dt - a_p), a_p lagged by one interval.
      coefficient  constant (C_a = Ca, default 0.5) | Zuber
                   (C_a = 0.5 (1 + 2 phi)/(1 - phi), phi = 1 - eps)
\*---------------------------------------------------------------------------*/

#ifndef addedMassForce_H
#define addedMassForce_H

#include "forceModel.H"

namespace Foam
{

class addedMassForce
:
    public forceModel
{
    enum class law { constant, Zuber };
    law law_;
    scalar Ca_;

public:

    TypeName("addedMass");

    addedMassForce
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    void add(const particleSample& s, particleForce& f) const override;

    word description() const override;

    unsigned needs() const override { return sampleDUDt; }

    bool addsApparentMass() const override { return true; }

    //- Ca (constant), the clear-fluid 0.5 (Zuber's grows with phi)
    scalar apparentMassCoefficient() const override;

    //- The coefficient C_a at void fraction eps
    scalar coefficient(const scalar eps) const;
};

} // End namespace Foam

#endif
