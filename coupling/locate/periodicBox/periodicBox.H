/*---------------------------------------------------------------------------*\
    libcoupling: periodicBox

    The axes along which the fluid mesh is periodic: a pair of cyclic patches
    (processorCyclic in a decomposed mesh) on the two faces of the mesh's box
    normal to that axis, the period the box's length along it. LIGGGHTS wraps
    an atom across a periodic boundary only when it rebuilds its neighbour
    lists, so a position it reports may lie up to skin/2 outside the box:
    wrap() brings it back before it is located. The cells across the local
    cyclic faces let a kernel walk over face neighbours continue through
    them (cellCells() holds internal faces only). Checked against the DEM's
    'boundary' at start-up: the two sides must wrap along the same axes with
    the same period.
\*---------------------------------------------------------------------------*/

#ifndef periodicBox_H
#define periodicBox_H

#include "polyMesh.H"
#include "FixedList.H"
#include "boundBox.H"
#include <cmath>

namespace Foam
{

class periodicBox
{
    //- Periodic along x, y, z
    FixedList<bool, 3> periodic_;

    //- The mesh's global box (the period is its length along an axis)
    boundBox box_;

    //- A patch that makes each axis periodic (for messages)
    FixedList<word, 3> patch_;

    //- For each cell, the cells across its local cyclic faces
    labelListList cyclicNeighbours_;

public:

    explicit periodicBox(const polyMesh& mesh);

    bool any() const { return periodic_[0] || periodic_[1] || periodic_[2]; }

    bool periodic(const direction d) const { return periodic_[d]; }

    scalar period(const direction d) const { return box_.span()[d]; }

    //- The mesh's global box
    const boundBox& box() const { return box_; }

    //- The point moved by whole periods into the box along periodic axes
    point wrap(const point& p) const
    {
        if (!any()) return p;
        point q(p);
        for (direction d = 0; d < 3; ++d)
        {
            if (!periodic_[d]) continue;
            const scalar L = box_.span()[d];
            const scalar lo = box_.min()[d];
            q[d] -= L*std::floor((q[d] - lo)/L);
            // round-off can put (lo - tiny) at lo + L
            if (q[d] >= lo + L) q[d] -= L;
        }
        return q;
    }

    //- The shortest periodic image of a separation
    vector minimumImage(const vector& r) const
    {
        if (!any()) return r;
        vector s(r);
        for (direction d = 0; d < 3; ++d)
        {
            if (!periodic_[d]) continue;
            const scalar L = box_.span()[d];
            s[d] -= L*std::round(s[d]/L);
        }
        return s;
    }

    //- Cells across celli's local cyclic faces (empty for most cells)
    const labelList& cyclicNeighbours(const label celli) const
    {
        return cyclicNeighbours_[celli];
    }

    //- Stop with an error unless the DEM wraps along the same axes with the
    //  same period: demPeriodic and the DEM box [lo, hi] from its input
    void checkDem
    (
        const FixedList<bool, 3>& demPeriodic,
        const FixedList<scalar, 3>& lo,
        const FixedList<scalar, 3>& hi,
        const fileName& input
    ) const;

    //- One line for the log ("none" or the axes and periods)
    string description() const;
};

} // End namespace Foam

#endif
