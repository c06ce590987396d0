/*---------------------------------------------------------------------------*\
    libcoupling: particleKernel

    The cells each particle covers and the share of the particle in each
    (weights summing to 1), stored compressed (one offset per particle). A
    share in the cell across a processor face (the neighbouring rank's) is
    an entry with a negative code: remote(boundary face).
    The void-fraction model builds it; the same weights then average
    particle quantities to cells and interpolate cell fields to particles,
    so that the two directions are exact adjoints (momentum conserved).
\*---------------------------------------------------------------------------*/

#ifndef particleKernel_H
#define particleKernel_H

#include "DynamicList.H"
#include "scalar.H"
#include "label.H"

namespace Foam
{

class particleKernel
{
    DynamicList<label> offsets_;
    DynamicList<label> cells_;
    DynamicList<scalar> weights_;

public:

    particleKernel() : offsets_(1, 0) {}

    void clear()
    {
        offsets_.clear();
        offsets_.append(0);
        cells_.clear();
        weights_.clear();
    }

    //- Add a weight for the particle being built (merges a repeated cell)
    void add(const label celli, const scalar w)
    {
        for (label k = offsets_.last(); k < cells_.size(); ++k)
        {
            if (cells_[k] == celli)
            {
                weights_[k] += w;
                return;
            }
        }
        cells_.append(celli);
        weights_.append(w);
    }

    //- Close the particle being built
    void close() { offsets_.append(cells_.size()); }

    //- Append particle i of another kernel as it is (a reused kernel)
    void append(const particleKernel& other, const label i)
    {
        for (label k = other.begin(i); k < other.end(i); ++k)
        {
            cells_.append(other.cells_[k]);
            weights_.append(other.weights_[k]);
        }
        close();
    }

    //- Take another kernel's contents, leaving it empty
    void transfer(particleKernel& other)
    {
        offsets_.transfer(other.offsets_);
        cells_.transfer(other.cells_);
        weights_.transfer(other.weights_);
        other.clear();
    }

    //- An entry for the cell across boundary face bf (face index less the
    //  internal faces) of a processor patch: a part of the particle that
    //  lies in the neighbouring rank's mesh; its weight travels there
    //  (codes from -2 down: -1 is never an entry)
    static label remote(const label bf) { return -2 - bf; }
    static bool isRemote(const label c) { return c < 0; }
    static label boundaryFace(const label c) { return -2 - c; }

    label nParticles() const { return offsets_.size() - 1; }
    label begin(const label i) const { return offsets_[i]; }
    label end(const label i) const { return offsets_[i + 1]; }
    label cell(const label k) const { return cells_[k]; }
    scalar weight(const label k) const { return weights_[k]; }
};

} // End namespace Foam

#endif
