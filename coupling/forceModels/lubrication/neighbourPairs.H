/*---------------------------------------------------------------------------*\
    libcoupling: neighbourPairs

    Visits every pair of points closer than a distance h, once: the points
    are binned on a grid of bins no smaller than h over their bounding box
    and put in bin order by a counting sort (no comparison sort, no hash
    table), so that each bin's points, and each row of three bins along x,
    are one contiguous range of a start table. A point is then paired with
    the rest of its bin and the bin after it along x (one range) and with
    its 4 forward rows (y+1, z), (y-1..y+1, z+1): five ranges read from the
    start table, the other 13 neighbours seeing it from their side. The
    distance test reads the points copied in bin order (contiguous).
    The grid has at most 8 bins per point (the bins grow on a sparse box).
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

    //- First sorted point of each bin (size bins + 1)
    List<label> start_;

    //- Each point's bin, then the points' indices in bin order
    List<key> bin_;
    List<label> order_;

    //- The points in bin order, and their bins
    List<point> xs_;
    List<key> sortedBin_;

    //- Bins per point at most (and never fewer bins than minBins allow)
    static constexpr key maxBinsPerPoint = 8;
    static constexpr key minBins = 64;

    //- Bins along one axis at most (a key that cannot overflow)
    static constexpr key maxBinsPerAxis = 1000000;

    //- Relative growth of the bin size beyond the estimate, so that the
    //  loop that fits the bins ends
    static constexpr scalar binGrowth = 1e-3;

public:

    //- Call visit(i, j, x[j] - x[i], |x[j] - x[i]|^2) for every pair of
    //  points closer than h, once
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

        // Bins of size b >= h, at most 8 per point (and never overflowing)
        const key maxBins = std::max(maxBinsPerPoint*key(n), key(minBins));
        scalar b = h;
        key nb[3];
        for (;;)
        {
            key total = 1;
            for (direction c = 0; c < 3; ++c)
            {
                const scalar cells = std::floor((hi[c] - lo[c])/b) + 1;
                nb[c] = cells < maxBinsPerAxis ? key(cells) : key(maxBinsPerAxis);
                total *= nb[c];
            }
            if (total <= maxBins) break;
            b *= std::cbrt(scalar(total)/scalar(maxBins)) + binGrowth;
        }
        const key nBins = nb[0]*nb[1]*nb[2];
        auto binOf = [&](const point& p, const direction c)
        {
            return std::min(key(std::floor((p[c] - lo[c])/b)), nb[c] - 1);
        };

        // Counting sort by bin (stable: a bin's points in index order)
        start_.setSize(nBins + 1);
        std::fill(start_.begin(), start_.end(), 0);
        bin_.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            const point& p = x[i];
            bin_[i] = binOf(p, 0) + nb[0]*(binOf(p, 1) + nb[1]*binOf(p, 2));
            ++start_[bin_[i] + 1];
        }
        // Running sum in a register (a sum through memory serialises on
        // store-to-load forwarding): start_[k + 1] = the end of bin k
        {
            label sum = 0;
            for (key k = 1; k <= nBins; ++k)
            {
                sum += start_[k];
                start_[k] = sum;
            }
        }
        order_.setSize(n);
        xs_.setSize(n);
        sortedBin_.setSize(n);
        // Scattered from the last point back, each bin filled from its end:
        // start_[k + 1] ends as bin k's start; then shifted down by one
        for (label i = n - 1; i >= 0; --i)
        {
            const label s = --start_[bin_[i] + 1];
            order_[s] = i;
            xs_[s] = x[i];
            sortedBin_[s] = bin_[i];
        }
        std::copy(start_.begin() + 1, start_.end(), start_.begin());
        start_[nBins] = n;

        const scalar h2 = h*h;
        const key rows[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
        for (label a = 0; a < n; ++a)
        {
            const key k = sortedBin_[a];
            const key bx = k % nb[0];
            const key by = (k/nb[0]) % nb[1];
            const key bz = k/(nb[0]*nb[1]);
            const point& xa = xs_[a];
            const label ia = order_[a];

            auto range = [&](const label from, const label to)
            {
                for (label c = from; c < to; ++c)
                {
                    const vector r = xs_[c] - xa;
                    const scalar r2 = magSqr(r);
                    if (r2 < h2) visit(ia, order_[c], r, r2);
                }
            };

            // The rest of its own bin and the next bin along x
            range(a + 1, start_[bx + 1 < nb[0] ? k + 2 : k + 1]);

            // Forward rows: (y+1, z) and (y-1..y+1, z+1), x-1..x+1 each
            const key xLo = std::max(bx - 1, key(0));
            const key xHi = std::min(bx + 1, nb[0] - 1);
            for (label r = 0; r < 4; ++r)
            {
                const key y = by + rows[r][0], z = bz + rows[r][1];
                if (y < 0 || y >= nb[1] || z >= nb[2]) continue;
                const key base = nb[0]*(y + nb[1]*z);
                range(start_[base + xLo], start_[base + xHi + 1]);
            }
        }
    }
};

} // End namespace Foam

#endif
