/*---------------------------------------------------------------------------*\
    libcoupling: cachedWalkLocate ('cachedWalk', the default)

    Starts from the particle's previous cell and walks across the face the
    point lies beyond, a few steps at most; particles move less than a cell
    per coupling interval, so this almost always ends in one or two tests.
    Falls back to the octree search when the walk leaves the local mesh or
    takes too many steps.
\*---------------------------------------------------------------------------*/

#ifndef cachedWalkLocate_H
#define cachedWalkLocate_H

#include "locateModel.H"

namespace Foam
{

class cachedWalkLocate
:
    public locateModel
{
public:

    TypeName("cachedWalk");

    cachedWalkLocate(const dictionary& dict, const fvMesh& mesh);

    label locate(const point& p, const label hint) const override;

    label locate
    (
        const point& p,
        const label hint,
        scalar& margin
    ) const override;

    word description() const override
    {
        return "walk from the previous cell, octree search when lost";
    }
};

} // End namespace Foam

#endif
