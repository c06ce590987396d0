/*---------------------------------------------------------------------------*\
    libcoupling: GidaspowErgunWenYuDrag ('GidaspowErgunWenYu')

    Gidaspow (1994): Ergun (1952) below eps = switchVoidFraction (0.8),
    Wen & Yu (1966) above. Per unit mixture volume
      Ergun:  beta = 150 (1-eps)^2 mu/(eps d^2) + 1.75 (1-eps) rho |Uf-v|/d
      Wen-Yu: beta = 0.75 Cd eps (1-eps) rho |Uf-v|/d eps^-2.65,
              Cd = 24/Re (1 + 0.15 Re^0.687), Re = eps rho |Uf-v| d/mu;
    per particle times V_p/(1-eps). With formulation A and a fixed bed the
    fluid momentum balance reproduces Ergun's pressure drop exactly.
\*---------------------------------------------------------------------------*/

#ifndef GidaspowErgunWenYuDrag_H
#define GidaspowErgunWenYuDrag_H

#include "forceModel.H"

namespace Foam
{

class GidaspowErgunWenYuDrag
:
    public forceModel
{
    scalar switchVoidFraction_;

public:

    TypeName("GidaspowErgunWenYu");

    GidaspowErgunWenYuDrag
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    void add(const particleSample& s, particleForce& f) const override;

    word description() const override;
};

} // End namespace Foam

#endif
