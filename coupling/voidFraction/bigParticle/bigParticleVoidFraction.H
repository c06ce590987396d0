/*---------------------------------------------------------------------------*\
    libcoupling: bigParticleVoidFraction ('bigParticle')

    For particles larger than cells: the PSI-Cell "staircase" of the
    bridging paper. The particle is represented by every cell whose centre
    lies inside the sphere (radius scaled by 'radiusFactor', default 1);
    its volume is spread over those cells in proportion to their volumes,
    so the covered cells share one void fraction. A particle that covers no
    cell centre falls back to its own cell. On several ranks the cells
    across a processor face whose centres it covers (the neighbouring
    rank's first layer) take their share too; cells further into the
    neighbouring rank are not seen, so a sphere reaching past that layer is
    spread over the cells this rank sees.
\*---------------------------------------------------------------------------*/

#ifndef bigParticleVoidFraction_H
#define bigParticleVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{

class bigParticleVoidFraction
:
    public voidFractionModel
{
    scalar radiusFactor_;

    // The cells across processor faces, by boundary face (face index less
    // the internal faces): centre, volume, rank and that rank's label
    List<point> nbrCentre_;
    List<scalar> nbrVolume_;
    List<label> nbrProc_;
    List<label> nbrCell_;
    // Whether this rank has processor faces at all (serial: the face loop is skipped)
    bool anyProcessor_;

public:

    TypeName("bigParticle");

    bigParticleVoidFraction
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const locateModel& locate
    );

    scalar addParticle
    (
        const point& p,
        const scalar r,
        const label celli,
        particleKernel& kernel
    ) const override;

    word description() const override
    {
        return "particle volume spread over the cells whose centres it"
               " covers (PSI-Cell staircase)";
    }
};

} // End namespace Foam

#endif
