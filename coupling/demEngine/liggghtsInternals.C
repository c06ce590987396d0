#include "liggghtsInternals.H"
#include "lammps.h"
#include "domain.h"
#include "modify.h"

bool liggghtsInternals::boxExists(void* lmp)
{
    return static_cast<LAMMPS_NS::LAMMPS*>(lmp)->domain->box_exist;
}


int liggghtsInternals::nFixesOfStyle(void* lmp, const char* style)
{
    return static_cast<LAMMPS_NS::LAMMPS*>(lmp)->modify->n_fixes_style_strict(style);
}
