/*---------------------------------------------------------------------------*\
    libcoupling: lubricationForce ('lubrication')

    Lubrication between close particles (Nguyen & Ladd 2002): along the line
    of centres, for a surface gap h below the cut-off hc,
      F = -6 pi mu r*^2 v_n (1/h - 1/hc),  r* = r1 r2/(r1 + r2),
    v_n the approach speed, h not below minGap (where the DEM contact takes
    over). Pairs are found by binning the particles a rank holds (neighbourPairs)
    (pairs split across ranks are not seen). Internal to the particles: no
    fluid reaction. Cost is timed by the cloud (time lubrication).
      cutoff  hc as a fraction of r* (default 0.5)
      minGap  h_min as a fraction of r* (default 0.01)
\*---------------------------------------------------------------------------*/

#ifndef lubricationForce_H
#define lubricationForce_H

#include "forceModel.H"
#include "neighbourPairs.H"

namespace Foam
{

class lubricationForce
:
    public forceModel
{
    scalar cutoff_;
    scalar minGap_;

    //- The pair search's sort buffer, kept from step to step
    mutable neighbourPairs pairs_;

public:

    TypeName("lubrication");

    lubricationForce
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    void add(const particleSample& s, particleForce& f) const override;

    word description() const override;

    bool pairwise() const override { return true; }

    void addPairForces
    (
        const UList<point>& x,
        const UList<vector>& v,
        const UList<scalar>& d,
        const periodicBox& periodic,
        UList<vector>& F
    ) const override;
};

} // End namespace Foam

#endif
