#include "periodicBox.H"
#include "cyclicPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "OStringStream.H"
#include "SubField.H"

namespace
{
    // A cyclic face's normal is along an axis to this (1 - |n_d|)
    constexpr Foam::scalar normalTolerance = 1e-6;
    // Cyclic faces on the box's planes, and the DEM box equal to the mesh's,
    // to this fraction of the box's length
    constexpr Foam::scalar boxTolerance = 1e-9;
    const char* const axisName[3] = {"x", "y", "z"};
}


Foam::periodicBox::periodicBox(const polyMesh& mesh)
:
    periodic_(false),
    box_(mesh.bounds()),
    patch_(word::null),
    cyclicNeighbours_(mesh.nCells())
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const fileName boundaryFile(mesh.boundaryMesh().objectPath());
    const vector span(box_.span());

    // This rank's cyclic faces, axis by axis (a decomposed mesh has its
    // cyclic faces in cyclic and processorCyclic patches)
    FixedList<label, 3> nFaces(0);
    label nBad = 0;
    word badPatch;
    string badWhy;
    for (const polyPatch& pp : patches)
    {
        word name;
        if (isA<processorCyclicPolyPatch>(pp))
        {
            name = refCast<const processorCyclicPolyPatch>(pp).referPatchName();
        }
        else if (isA<processorPolyPatch>(pp))
        {
            continue;
        }
        else if (isA<cyclicPolyPatch>(pp))
        {
            name = pp.name();
        }
        else if (pp.coupled())
        {
            // cyclicAMI, cyclicACMI: non-conformal, not a box's period
            if (pp.size() && !nBad++)
            {
                badPatch = pp.name();
                badWhy = "is " + pp.type() + ": libcoupling wraps particles"
                    " across conformal 'cyclic' pairs only";
            }
            continue;
        }
        else
        {
            continue;
        }
        const vectorField nf(pp.faceNormals());
        const vectorField cf(pp.faceCentres());
        forAll(nf, i)
        {
            direction axis = 3;
            for (direction d = 0; d < 3; ++d)
            {
                if (1 - mag(nf[i][d]) < normalTolerance) axis = d;
            }
            const bool onPlane =
                axis < 3
             && (
                    mag(cf[i][axis] - box_.min()[axis]) < boxTolerance*span[axis]
                 || mag(cf[i][axis] - box_.max()[axis]) < boxTolerance*span[axis]
                );
            if (!onPlane)
            {
                if (!nBad++)
                {
                    badPatch = name;
                    OStringStream os;
                    os  << "has a face at " << cf[i] << " with normal " << nf[i]
                        << ": libcoupling needs cyclic pairs normal to x, y or"
                        << " z on the two faces of the mesh's box " << box_;
                    badWhy = os.str();
                }
                continue;
            }
            ++nFaces[axis];
            if (patch_[axis].empty()) patch_[axis] = name;
        }
    }

    // The first bad patch of any rank, then the axes over all ranks
    if (returnReduce(nBad, sumOp<label>()) > 0)
    {
        List<word> badPatches(Pstream::nProcs());
        List<string> whys(Pstream::nProcs());
        badPatches[Pstream::myProcNo()] = badPatch;
        whys[Pstream::myProcNo()] = badWhy;
        Pstream::gatherList(badPatches);
        Pstream::gatherList(whys);
        forAll(badPatches, proci)
        {
            if (!badPatches[proci].empty())
            {
                FatalErrorInFunction
                    << boundaryFile << ": patch " << badPatches[proci] << " "
                    << whys[proci].c_str() << exit(FatalError);
            }
        }
        FatalErrorInFunction << boundaryFile << ": bad cyclic patch"
            << exit(FatalError);
    }
    for (direction d = 0; d < 3; ++d)
    {
        periodic_[d] = returnReduce(nFaces[d], sumOp<label>()) > 0;
        // the name from the lowest rank that has one
        List<word> names(Pstream::nProcs());
        names[Pstream::myProcNo()] = patch_[d];
        Pstream::gatherList(names);
        Pstream::scatterList(names);
        patch_[d] = word::null;
        for (const word& n : names)
        {
            if (!n.empty()) { patch_[d] = n; break; }
        }
    }

    // The cells across local cyclic faces (both halves of each pair)
    for (const polyPatch& pp : patches)
    {
        if (!isA<cyclicPolyPatch>(pp)) continue;
        const cyclicPolyPatch& cp = refCast<const cyclicPolyPatch>(pp);
        const labelUList& own = cp.faceCells();
        const labelUList& nbr = cp.neighbPatch().faceCells();
        forAll(own, i)
        {
            labelList& across = cyclicNeighbours_[own[i]];
            if (!across.found(nbr[i])) across.append(nbr[i]);
        }
    }
}


void Foam::periodicBox::checkDem
(
    const FixedList<bool, 3>& demPeriodic,
    const FixedList<scalar, 3>& lo,
    const FixedList<scalar, 3>& hi,
    const fileName& input
) const
{
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d] && !demPeriodic[d])
        {
            FatalErrorInFunction
                << "the fluid mesh is periodic along " << axisName[d]
                << " (cyclic patch " << patch_[d] << " in constant/polyMesh/"
                << "boundary) but the LIGGGHTS input " << input << " is not:"
                << " its 'boundary' must be p along " << axisName[d]
                << exit(FatalError);
        }
        if (!periodic_[d] && demPeriodic[d])
        {
            FatalErrorInFunction
                << "the LIGGGHTS input " << input << " is periodic along "
                << axisName[d] << " ('boundary' p) but the fluid mesh has no"
                << " cyclic patch pair normal to " << axisName[d]
                << " in constant/polyMesh/boundary: make the two sides agree"
                << exit(FatalError);
        }
        if (!periodic_[d]) continue;
        const scalar tol = boxTolerance*period(d);
        if
        (
            mag(lo[d] - box_.min()[d]) > tol
         || mag(hi[d] - box_.max()[d]) > tol
        )
        {
            FatalErrorInFunction
                << "periodic along " << axisName[d] << ": the LIGGGHTS box "
                << "of " << input << " spans [" << lo[d] << ", " << hi[d]
                << "] (period " << hi[d] - lo[d] << "), the fluid mesh ["
                << box_.min()[d] << ", " << box_.max()[d] << "] (period "
                << period(d) << ", cyclic patch " << patch_[d] << " in"
                << " constant/polyMesh/boundary): the periods must be equal"
                << " (build the LIGGGHTS region from ${mesh_" << axisName[d]
                << "min} ... ${mesh_" << axisName[d] << "max})"
                << exit(FatalError);
        }
    }
}


Foam::string Foam::periodicBox::description() const
{
    if (!any()) return "none";
    OStringStream os;
    for (direction d = 0; d < 3; ++d)
    {
        if (!periodic_[d]) continue;
        os  << axisName[d] << " (period " << period(d) << ", patch "
            << patch_[d] << ") ";
    }
    return os.str();
}
