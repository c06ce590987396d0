#include "liggghtsInternals.H"
#include "lammps.h"
#include "domain.h"
#include "modify.h"
#include "update.h"
#include "input.h"
#include "variable.h"
#include <vector>
#include <cstring>

bool liggghtsInternals::boxExists(void* lmp)
{
    return static_cast<LAMMPS_NS::LAMMPS*>(lmp)->domain->box_exist;
}


int liggghtsInternals::nFixesOfStyle(void* lmp, const char* style)
{
    return static_cast<LAMMPS_NS::LAMMPS*>(lmp)->modify->n_fixes_style_strict(style);
}


long liggghtsInternals::timestep(void* lmp)
{
    return static_cast<LAMMPS_NS::LAMMPS*>(lmp)->update->ntimestep;
}


void liggghtsInternals::periodicBox
(
    void* lmp, bool periodic[3], double lo[3], double hi[3]
)
{
    const LAMMPS_NS::Domain* d = static_cast<LAMMPS_NS::LAMMPS*>(lmp)->domain;
    for (int i = 0; i < 3; ++i)
    {
        periodic[i] = d->periodicity[i] != 0;
        lo[i] = d->boxlo[i];
        hi[i] = d->boxhi[i];
    }
}


std::string liggghtsInternals::variable(void* lmp, const char* name)
{
    LAMMPS_NS::Variable* v = static_cast<LAMMPS_NS::LAMMPS*>(lmp)->input->variable;
    std::vector<char> n(name, name + std::strlen(name) + 1);
    if (v->find(n.data()) < 0) return std::string();
    const char* s = v->retrieve(n.data());
    return s ? std::string(s) : std::string();
}
