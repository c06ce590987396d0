/*---------------------------------------------------------------------------*\
    libcoupling: dividedVoidFraction ('divided')

    The sphere is cut into 29 parts of equal volume: a core and two shells
    of 14 parts each (6 axis and 8 diagonal directions); each part's volume
    goes to the cell holding its representative point. Smooths eps for
    particles comparable with cells.
\*---------------------------------------------------------------------------*/

#ifndef dividedVoidFraction_H
#define dividedVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{

class dividedVoidFraction
:
    public voidFractionModel
{
    //- Offsets of the 29 points for a unit radius
    List<vector> unitPoints_;

    //- The same, component by component (the first cell's test of all
    //  parts at once is a loop the compiler vectorises)
    static const label nParts = 29;
    scalar ux_[nParts], uy_[nParts], uz_[nParts];

    //- The largest of their distances from the centre
    scalar reach_;

    // Scratch of addParticle, kept to avoid reallocation: the cells the
    // particle's reach overlaps, and for each the planes a part may lie
    // beyond (near_[nearStart_[j] ... nearStart_[j+1]]) and the margin the
    // other planes allow
    mutable DynamicList<label> cells_;
    mutable DynamicList<label> nearStart_;
    mutable DynamicList<label> near_;
    mutable DynamicList<scalar> farMargin_;
    mutable DynamicList<label> partsInCell_;    //!< parts found in cells_[j]
    mutable DynamicList<label> landed_;     //!< j in order of first part

    //- Each part's largest distance beyond a near plane of its particle's
    //  own cell (scratch)
    mutable scalar dFirst_[nParts];

    //- Index in cells_ of celli, its near planes found on first visit
    label visit(const label celli, const point& p, const scalar reach) const;

    //- The kernel code of the cell across celli's plane when that plane is
    //  a processor face (particleKernel::remote), else -1
    label acrossProcessorFace(const label celli, const label plane) const;

public:

    TypeName("divided");

    dividedVoidFraction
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
        return "particle volume split over the cells it overlaps (29 parts)";
    }
};

} // End namespace Foam

#endif
