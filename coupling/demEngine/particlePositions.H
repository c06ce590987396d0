/*---------------------------------------------------------------------------*\
    libcoupling: particlePositions

    The particles a user brings: dem.positionsFile in couplingProperties
    names a text file with one particle a line,

        x y z d            (position [m], diameter [m]; at rest)
        x y z d u v w      (and velocity [m/s])

    blank lines and everything after '#' or '//' ignored. Every row is
    checked here (column count, numbers, d > 0, centre inside the fluid
    mesh's box): a bad row is an error naming the file and its line. The
    rows become one LIGGGHTS data file (dem/out/positions.data), which
    liggghtsEngine adds with 'read_data <file> add' after the input: one
    log line for the whole set, where create_atoms prints one a particle.
    The atom type is dem.positionsType (default 1), the density
    dem.positionsDensity [kg/m^3].
\*---------------------------------------------------------------------------*/

#ifndef particlePositions_H
#define particlePositions_H

#include "fvCFD.H"

namespace Foam
{

class particlePositions
{
    //- The file as the dictionary names it, and as read
    fileName file_;
    fileName path_;

    label type_;
    scalar density_;

    //- One row per particle: x y z d u v w
    List<FixedList<scalar, 7>> rows_;

    void read(const dictionary& demDict, const boundBox& box);

public:

    //- Read and check dem.positionsFile (relative to the case folder)
    particlePositions(const dictionary& demDict, const Time& runTime, const boundBox& box);

    label size() const { return rows_.size(); }

    const fileName& file() const { return file_; }

    //- Write the LIGGGHTS data file (master only), ids from firstId on
    void writeData(const fileName& dataFile, label firstId) const;
};

} // End namespace Foam

#endif
