/*---------------------------------------------------------------------------*\
    neighbourPairsCheck (test application)

    Checks libcoupling's neighbourPairs against a brute-force search on
    point sets that stress the binning (random box, a thin line, one bin,
    a lattice on the bin boundaries, far from the origin, two clusters far
    apart): every pair closer than the bin size must be visited exactly
    once, no pair twice and no pair further apart, and the separation
    handed over must be x[j] - x[i].
    Prints one line per set: "set <name> points N close C found F missed M
    repeated R beyond B misreported S".
\*---------------------------------------------------------------------------*/

#include "neighbourPairs.H"
#include "Random.H"
#include "IOstreams.H"
#include <set>
#include <utility>

using namespace Foam;

static void check(const word& name, const List<point>& x, const scalar h)
{
    std::set<std::pair<label, label>> visited;
    label repeated = 0, beyond = 0, misreported = 0;
    neighbourPairs pairs;
    pairs.forAllPairs
    (
        x, h,
        [&](const label i, const label j, const vector& r, const scalar r2)
        {
            const auto key = std::make_pair(min(i, j), max(i, j));
            if (i == j || !visited.insert(key).second) ++repeated;
            if (magSqr(x[j] - x[i]) >= sqr(h)) ++beyond;
            // the separation handed over is x[j] - x[i] and its square
            if (r != x[j] - x[i] || r2 != magSqr(r)) ++misreported;
        }
    );

    label close = 0, found = 0, missed = 0;
    forAll(x, i)
    {
        for (label j = i + 1; j < x.size(); ++j)
        {
            if (magSqr(x[j] - x[i]) < sqr(h))
            {
                ++close;
                if (visited.count(std::make_pair(i, j))) ++found;
                else ++missed;
            }
        }
    }
    Info<< "set " << name << " points " << x.size() << " close " << close
        << " found " << found << " missed " << missed
        << " repeated " << repeated << " beyond " << beyond
        << " misreported " << misreported << nl;
}


int main()
{
    Random rnd(1234);
    const scalar h = 1.25e-3;
    auto uniform = [&](const label n, const vector& lo, const vector& span)
    {
        List<point> x(n);
        for (point& p : x)
        {
            for (direction c = 0; c < 3; ++c)
            {
                p[c] = lo[c] + span[c]*rnd.sample01<scalar>();
            }
        }
        return x;
    };

    check("box", uniform(3000, vector(0, 0, 0), vector(12*h, 9*h, 7*h)), h);
    check("line", uniform(2000, vector(-1, 2, 3), vector(400*h, 0.1*h, 0.1*h)), h);
    check("oneBin", uniform(300, vector(0, 0, 0), vector(0.9*h, 0.9*h, 0.9*h)), h);
    check("far", uniform(2000, vector(1e3, -5e2, 7), vector(8*h, 8*h, 8*h)), h);

    // A simple-cubic lattice of spacing h (on the bin boundaries) and one
    // of spacing 0.999 h (every neighbour just inside reach)
    for (const scalar s : {1.0, 0.999})
    {
        List<point> x;
        for (label i = 0; i < 12; ++i)
        for (label j = 0; j < 10; ++j)
        for (label k = 0; k < 8; ++k)
        {
            x.append(point(i*s*h, j*s*h, k*s*h));
        }
        check(s == 1.0 ? "lattice" : "latticeInside", x, h);
    }

    // Two clusters 1000 h apart along every axis: 1e9 bins of h, so the
    // grid's bins grow to keep at most 8 per point
    {
        List<point> x(uniform(600, vector(0, 0, 0), vector(6*h, 6*h, 6*h)));
        x.append(uniform(600, vector(1e3*h, 1e3*h, 1e3*h), vector(6*h, 6*h, 6*h)));
        check("sparse", x, h);
    }

    check("two", List<point>({point(0, 0, 0), point(0.5*h, 0.5*h, 0.5*h)}), h);
    check("one", List<point>({point(0, 0, 0)}), h);
    return 0;
}
