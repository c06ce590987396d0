#include "particleExchange.H"
#include "PstreamBuffers.H"

Foam::particleExchange::particleExchange(const boundBox& localBox)
:
    procBoxes_(Pstream::nProcs())
{
    procBoxes_[Pstream::myProcNo()] = localBox;
    Pstream::gatherList(procBoxes_);
    Pstream::scatterList(procBoxes_);
}


Foam::labelList Foam::particleExchange::route
(
    const labelUList& misfits,
    const UList<point>& x,
    const UList<vector>& v,
    const UList<vector>& a,
    const UList<scalar>& d,
    const UList<scalar>& rho,
    const locateModel& locate,
    particleData& guests
)
{
    guestProc_.clear();
    guestIndex_.clear();
    misfits_ = misfits;
    labelList found(misfits.size(), 0);
    if (!Pstream::parRun())
    {
        return found;
    }

    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    // Round 1: misfits to the ranks whose box holds them
    List<DynamicList<label>> sendIdx(nProcs);
    forAll(misfits, k)
    {
        const point& p = x[k];
        for (label proc = 0; proc < nProcs; ++proc)
        {
            if (proc != me && procBoxes_[proc].contains(p))
            {
                sendIdx[proc].append(k);
            }
        }
    }

    PstreamBuffers send1(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        const labelList& ks = sendIdx[proc];
        labelList idx(ks.size());
        pointField px(ks.size());
        vectorField pv(ks.size()), pa(ks.size());
        scalarField pd(ks.size()), pr(ks.size());
        forAll(ks, j)
        {
            const label i = ks[j];
            idx[j] = i;
            px[j] = x[i];
            pv[j] = v[i];
            pa[j] = a[i];
            pd[j] = d[i];
            pr[j] = rho[i];
        }
        UOPstream os(proc, send1);
        os << idx << px << pv << pa << pd << pr;
    }
    send1.finishedSends();

    // Locate what arrived; keep what lies in this rank's cells
    List<DynamicList<label>> foundIdx(nProcs);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UIPstream is(proc, send1);
        labelList idx;
        pointField px;
        vectorField pv, pa;
        scalarField pd, pr;
        is >> idx >> px >> pv >> pa >> pd >> pr;
        forAll(idx, j)
        {
            const label c = locate.locate(px[j], -1);
            if (c < 0) continue;
            guests.x.append(px[j]);
            guests.v.append(pv[j]);
            guests.a.append(pa[j]);
            guests.d.append(pd[j]);
            guests.rho.append(pr[j]);
            guests.cell.append(c);
            guestProc_.append(proc);
            guestIndex_.append(idx[j]);
            foundIdx[proc].append(idx[j]);
        }
    }

    // Round 2: tell the owners which misfits were found
    PstreamBuffers send2(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UOPstream os(proc, send2);
        os << labelList(foundIdx[proc]);
    }
    send2.finishedSends();
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UIPstream is(proc, send2);
        labelList idx;
        is >> idx;
        for (const label k : idx) ++found[k];
    }

    return found;
}


void Foam::particleExchange::returnForces
(
    const UList<vector>& guestForces,
    const UList<scalar>& guestMasses,
    UList<vector>& forces,
    UList<scalar>& masses
) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    List<DynamicList<label>> idx(nProcs);
    List<DynamicList<vector>> F(nProcs);
    List<DynamicList<scalar>> M(nProcs);
    forAll(guestProc_, g)
    {
        idx[guestProc_[g]].append(guestIndex_[g]);
        F[guestProc_[g]].append(guestForces[g]);
        M[guestProc_[g]].append(guestMasses[g]);
    }

    PstreamBuffers buf(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UOPstream os(proc, buf);
        os << labelList(idx[proc]) << vectorField(F[proc]) << scalarField(M[proc]);
    }
    buf.finishedSends();
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UIPstream is(proc, buf);
        labelList i;
        vectorField f;
        scalarField m;
        is >> i >> f >> m;
        forAll(i, j)
        {
            forces[misfits_[i[j]]] += f[j];
            masses[misfits_[i[j]]] += m[j];
        }
    }
}
