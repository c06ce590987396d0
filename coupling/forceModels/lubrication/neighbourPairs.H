/*---------------------------------------------------------------------------*\
    libcoupling: neighbourPairs

    Visits every pair of points closer than a distance h, once, without a
    per-step hash table: the points are binned on a grid of cell h over
    their bounding box, sorted by bin (one sort of 64-bit keys), and each
    occupied bin is paired with itself and its 13 forward neighbours (the
    other 13 see it from their side). A forward row of three bins is one
    contiguous key range; taking the bins in key order, each row's range
    only moves forward, so one cursor per row finds it (no search). The
    distance test reads the points copied in bin order (contiguous).
\*---------------------------------------------------------------------------*/

#ifndef neighbourPairs_H
#define neighbourPairs_H

#include "List.H"
#include "point.H"
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace Foam
{

class neighbourPairs
{
    typedef std::int64_t key;

    List<std::pair<key, label>> sorted_;

    //- The points in bin order (contiguous reads in the pair loops)
    List<point> xs_;

public:

    //- Call visit(i, j) for every pair of points closer than h, once
    template<class Visit>
    void forAllPairs(const UList<point>& x, const scalar h, Visit visit)
    {
        const label n = x.size();
        if (n < 2) return;

        point lo(x[0]), hi(x[0]);
        for (const point& p : x)
        {
            lo = min(lo, p);
            hi = max(hi, p);
        }
        key nb[3];
        for (direction c = 0; c < 3; ++c)
        {
            nb[c] = key(std::floor((hi[c] - lo[c])/h)) + 1;
        }
        auto binOf = [&](const point& p, const direction c)
        {
            return std::min(key(std::floor((p[c] - lo[c])/h)), nb[c] - 1);
        };

        sorted_.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            const key bx = binOf(x[i], 0), by = binOf(x[i], 1), bz = binOf(x[i], 2);
            sorted_[i] = std::make_pair(bx + nb[0]*(by + nb[1]*bz), i);
        }
        std::sort(sorted_.begin(), sorted_.end());
        xs_.setSize(n);
        for (label k = 0; k < n; ++k) xs_[k] = x[sorted_[k].second];
        const scalar h2 = h*h;
        auto pair = [&](const label a, const label b)
        {
            if (magSqr(xs_[b] - xs_[a]) < h2)
            {
                visit(sorted_[a].second, sorted_[b].second);
            }
        };

        // One cursor per forward row: as the bins are taken in key order,
        // each row's first key only grows, so the cursors only move forward
        const key rows[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
        label cursor[4] = {0, 0, 0, 0};

        label s = 0;
        while (s < n)
        {
            const key k = sorted_[s].first;
            label e = s + 1;
            while (e < n && sorted_[e].first == k) ++e;

            const key bx = k % nb[0];
            const key by = (k/nb[0]) % nb[1];
            const key bz = k/(nb[0]*nb[1]);

            // The bin with itself, then with the next bin along x
            for (label a = s; a < e; ++a)
            {
                for (label b = a + 1; b < e; ++b)
                {
                    pair(a, b);
                }
            }
            if (bx + 1 < nb[0])
            {
                for (label b = e; b < n && sorted_[b].first == k + 1; ++b)
                {
                    for (label a = s; a < e; ++a)
                    {
                        pair(a, b);
                    }
                }
            }

            // Forward rows: (y+1, z) and (y-1..y+1, z+1), x-1..x+1 each
            for (label ri = 0; ri < 4; ++ri)
            {
                const key y = by + rows[ri][0], z = bz + rows[ri][1];
                if (y < 0 || y >= nb[1] || z >= nb[2]) continue;
                const key base = nb[0]*(y + nb[1]*z);
                const key kLo = base + std::max(bx - 1, key(0));
                const key kHi = base + std::min(bx + 1, nb[0] - 1);
                label& b0 = cursor[ri];
                while (b0 < n && sorted_[b0].first < kLo) ++b0;
                for (label b = b0; b < n && sorted_[b].first <= kHi; ++b)
                {
                    for (label a = s; a < e; ++a)
                    {
                        pair(a, b);
                    }
                }
            }
            s = e;
        }
    }
};

} // End namespace Foam

#endif
