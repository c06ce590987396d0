/*---------------------------------------------------------------------------*\
    libcoupling: liggghtsInternals

    The few questions libcoupling asks of LIGGGHTS's own classes (not its C
    library interface). Kept in one translation unit without OpenFOAM's
    headers: LIGGGHTS's 'class Pair' clashes with Foam::Pair.
\*---------------------------------------------------------------------------*/

#ifndef liggghtsInternals_H
#define liggghtsInternals_H

#include <string>

namespace liggghtsInternals
{
    //- Does the instance have a simulation box?
    bool boxExists(void* lmp);

    //- How many fixes of this style (exact name) the instance has
    int nFixesOfStyle(void* lmp, const char* style);

    //- The current time step number
    long timestep(void* lmp);

    //- The box's periodic flags (LIGGGHTS 'boundary p') and its bounds
    void periodicBox(void* lmp, bool periodic[3], double lo[3], double hi[3]);

    //- A variable's value as text ("" if the input defines none)
    std::string variable(void* lmp, const char* name);
}

#endif
