/*---------------------------------------------------------------------------*\
    libcoupling: particleCache

    What the coupling remembers of each DEM atom (by id) from one coupling
    step to the next: its velocity (for the acceleration the added-mass
    model reads), its cell, and where its kernel was built, how far it may
    move with that kernel unchanged (the margin the locate and void-fraction
    models return) and the kernel's place in the previous step's kernel.
    Particles in a packed or slowly moving bed keep their cell and kernel
    for many steps: the locate walk and the kernel are then skipped, with
    results identical to rebuilding them.
    The entries are kept in the DEM's atom order, so that a step whose
    atoms are those of the last, in the same order (most steps: LIGGGHTS
    reorders its atoms only when it sorts them, exchanges them between
    ranks, inserts or deletes), reads them in sequence with no lookup. Any
    other step re-aligns them by id once (atoms new to this rank start
    empty, atoms that left are dropped).
\*---------------------------------------------------------------------------*/

#ifndef particleCache_H
#define particleCache_H

#include "Map.H"
#include "DynamicList.H"
#include "point.H"

namespace Foam
{

class particleCache
{
public:

    struct entry
    {
        point x0 = Zero;        //!< where the cell and kernel were found
        scalar r = -1;          //!< radius they were built for
        label cell = -1;        //!< its cell on this rank, -1 when unknown
        scalar margin = 0;      //!< distance it may move from x0
        label kernelIndex = -1; //!< index in the previous step's kernel
        vector v = Zero;        //!< velocity at the previous step
        bool hasVelocity = false;
    };

private:

    DynamicList<label> tags_;       //!< atom id of entry i
    DynamicList<entry> entries_;    //!< entry i: the step's atom i

    // Re-alignment scratch, kept to avoid reallocation
    DynamicList<label> newTags_;
    DynamicList<entry> newEntries_;
    Map<label> indexOf_;

public:

    //- Align the entries with this step's atoms: n of them, tagOf(i) the
    //  id of atom i; afterwards entry i belongs to atom i
    template<class TagOf>
    void align(const label n, TagOf tagOf)
    {
        bool same = (n == tags_.size());
        for (label i = 0; same && i < n; ++i)
        {
            same = (tags_[i] == tagOf(i));
        }
        if (same) return;

        indexOf_.clear();
        forAll(tags_, k) indexOf_.set(tags_[k], k);
        newTags_.setSize(n);
        newEntries_.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            const label tag = tagOf(i);
            const auto iter = indexOf_.cfind(tag);
            newTags_[i] = tag;
            newEntries_[i] = iter.found() ? entries_[iter.val()] : entry();
        }
        tags_.swap(newTags_);
        entries_.swap(newEntries_);
    }

    entry& operator[](const label i) { return entries_[i]; }

    label size() const { return entries_.size(); }
};

} // End namespace Foam

#endif
