/*---------------------------------------------------------------------------*\
    libcoupling: particleExchange

    OpenFOAM and LIGGGHTS decompose the domain differently, so a rank can
    own DEM atoms whose centres lie in another rank's cells ("misfits").
    Only those travel: each misfit is sent point-to-point (PstreamBuffers)
    to the ranks whose mesh box contains it; the rank that finds it in its
    cells keeps it as a guest for this coupling step and sends its force
    back. Cost per coupling step: O(misfits) data and one exchange of
    counts with the neighbouring ranks; no all-to-all of every particle.
\*---------------------------------------------------------------------------*/

#ifndef particleExchange_H
#define particleExchange_H

#include "fvMesh.H"
#include "boundBox.H"
#include "locateModel.H"

namespace Foam
{

class particleExchange
{
    //- Every rank's mesh box (gathered once)
    List<boundBox> procBoxes_;

    //- This rank's misfits of this step (indices into its particle arrays)
    labelList misfits_;

    //- Guests held this step: the rank they came from and their misfit
    //  number there
    DynamicList<label> guestProc_;
    DynamicList<label> guestIndex_;

public:

    struct particleData
    {
        DynamicList<point> x;
        DynamicList<vector> v;
        DynamicList<vector> a;
        DynamicList<scalar> d;
        DynamicList<scalar> rho;
        DynamicList<label> cell;

        //- Empty, keeping the capacity (no reallocation at every step)
        void clear()
        {
            x.clear(); v.clear(); a.clear(); d.clear(); rho.clear();
            cell.clear();
        }
    };

    explicit particleExchange(const boundBox& localBox);

    //- Send misfits (misfits: their indices in this rank's particle arrays;
    //  x, v, a, d, rho: their data, entry k for misfit k), append the
    //  guests this rank finds to 'guests', and return for each misfit how
    //  many ranks found it (0: outside the fluid mesh)
    labelList route
    (
        const labelUList& misfits,
        const UList<point>& x,
        const UList<vector>& v,
        const UList<vector>& a,
        const UList<scalar>& d,
        const UList<scalar>& rho,
        const locateModel& locate,
        particleData& guests
    );

    //- Send the guests' forces and added masses home; add the returned
    //  ones to 'forces' and 'masses' (indexed like the arrays given to route)
    void returnForces
    (
        const UList<vector>& guestForces,
        const UList<scalar>& guestMasses,
        UList<vector>& forces,
        UList<scalar>& masses
    ) const;
};

} // End namespace Foam

#endif
