/*---------------------------------------------------------------------------*\
    libcoupling: cellFacePlanes

    Every cell's face planes, stored cell by cell in one contiguous array:
    the unit normal pointing out of the cell, the plane's offset (n & Cf)
    and the cell across (-1 beyond a boundary or processor face).
    The signed distance of a point to a face plane is then one dot product
    (no face lookup, no square root); the locate walk and the void-fraction
    models test many points per particle against these planes.
\*---------------------------------------------------------------------------*/

#ifndef cellFacePlanes_H
#define cellFacePlanes_H

#include "polyMesh.H"

namespace Foam
{

class cellFacePlanes
{
    labelList offsets_;     //!< cell i's planes: [offsets_[i], offsets_[i+1])
    vectorField normal_;    //!< outward unit normals
    scalarField offset_;    //!< n & Cf
    labelList across_;      //!< cell across the face, or -1
    label maxPlanes_;       //!< the most planes of any cell

public:

    explicit cellFacePlanes(const polyMesh& mesh);

    label begin(const label celli) const { return offsets_[celli]; }
    label end(const label celli) const { return offsets_[celli + 1]; }
    label maxPlanesPerCell() const { return maxPlanes_; }

    const vector& normal(const label k) const { return normal_[k]; }
    scalar offset(const label k) const { return offset_[k]; }
    label across(const label k) const { return across_[k]; }

    //- Signed distance of p to plane k (positive outside the cell)
    scalar distance(const point& p, const label k) const
    {
        return (normal_[k] & p) - offset_[k];
    }

    //- The largest signed distance of p to celli's planes (minus the
    //  margin when p lies inside) and the plane it belongs to
    scalar maxDistance(const point& p, const label celli, label& plane) const
    {
        scalar dMax = -GREAT;
        plane = -1;
        for (label k = offsets_[celli]; k < offsets_[celli + 1]; ++k)
        {
            const scalar d = distance(p, k);
            if (d > dMax)
            {
                dMax = d;
                plane = k;
            }
        }
        return dMax;
    }
};

} // End namespace Foam

#endif
