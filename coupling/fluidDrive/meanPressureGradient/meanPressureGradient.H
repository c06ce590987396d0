/*---------------------------------------------------------------------------*\
    libcoupling: meanPressureGradient (couplingProperties
    'meanPressureGradient')

    The part of the pressure gradient a periodic box cannot hold: p is
    periodic, so its mean gradient is zero and nothing carries the weight of
    the suspension; the mixture would fall freely. A uniform body force on the
    fluid stands for it:

      type none;            default: no force
      type fixed;           a prescribed mean kinematic pressure gradient
      gradient (0 0 -14.7); [m/s^2] = grad(P)/rho_f: -gradient on the fluid
      type mixtureWeight;   the uniform force that keeps the fluid's mean
                            momentum (sum of eps U V) at its start value:
                            at steady state it balances the weight of fluid
                            and particles (rho_mix g), whatever the drag law

    The particles do not see the mean gradient: their buoyancy must come
    from 'archimedes' in formulation B (the pressureGradient force samples
    the periodic p only, so it and formulation A are refused with a drive). The applied force and the mean
    pressure gradient it stands for [Pa/m] are in the log.
\*---------------------------------------------------------------------------*/

#ifndef meanPressureGradient_H
#define meanPressureGradient_H

#include "couplingControl.H"
#include "volFields.H"
#include "Enum.H"

namespace Foam
{

class meanPressureGradient
{
public:

    enum class driveType { none, fixed, mixtureWeight };

    static const Enum<driveType> driveNames;

private:

    const fvMesh& mesh_;
    driveType type_;
    bool formulationA_;
    scalar rhoFluid_;

    //- The prescribed gradient (fixed) [m/s^2]
    vector gradient_;

    //- The mean momentum held (mixtureWeight): the first step's
    vector target_;
    bool hasTarget_;

    //- The uniform force of the last step per unit fluid density [m/s^2]
    vector force_;

public:

    meanPressureGradient(const couplingControl& control, const fvMesh& mesh);

    bool active() const { return type_ != driveType::none; }

    //- The force on the fluid of this step per unit fluid density, from the
    //  other terms of the momentum equation as they stand
    tmp<volVectorField> force
    (
        const volScalarField& eps,
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField& Ksl,
        const volVectorField& KslUs,
        const volVectorField& fExplicit,
        const dimensionedVector& g
    );

    //- The last step's force as the mean pressure gradient [Pa/m] it
    //  stands for (grad P = -rho_f force)
    vector gradP() const { return -rhoFluid_*force_; }
};

} // End namespace Foam

#endif
