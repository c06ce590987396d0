/*---------------------------------------------------------------------------*\
    libcoupling: noSmoothing ('none', the default)

    The fields stay as the void-fraction model's kernels deposit them.
\*---------------------------------------------------------------------------*/

#ifndef noSmoothing_H
#define noSmoothing_H

#include "smoothingModel.H"

namespace Foam
{

class noSmoothing
:
    public smoothingModel
{
public:

    TypeName("none");

    noSmoothing(const dictionary& dict, const fvMesh& mesh)
    :
        smoothingModel(dict, mesh)
    {}

    using smoothingModel::smooth;

    bool active() const override { return false; }

    void setDiameter(const scalar) override {}

    void smooth(scalarField&) const override {}

    word description() const override
    {
        return "none (the void-fraction model's kernels alone)";
    }
};

} // End namespace Foam

#endif
