/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::evaporationModels::diffusionControlled

Description
    Isothermal, diffusion-controlled evaporation: eq. 5 of Breinlinger,
    Hashibon, Kraft, J. Am. Ceram. Soc. 98 (2015) 1778:

        alphaDotEv = -1/2 D kappa (c_f - c_inf)/rho_l |grad(alpha)|

    kappa is the interface curvature, positive for a convex drop: with
    n = grad(alpha)/|grad(alpha)| pointing into the liquid, kappa = -div(n),
    so kappa = 2/R for a sphere of liquid and a drop shrinks as
    dR/dt = -D (c_f - c_inf)/(rho_l R), the d^2-law
        R^2 = R0^2 - 2 D (c_f - c_inf) t/rho_l.

    Numerics (each measured in validation/d2Law):
    - Curvature. From alpha smoothed nCurvatureSmoothing times
      (sprayGranule::smoothedCurvature, see interfaceCurvature.H): the sharp
      interface's -div(n) is ~20 % low at every resolution.
    - Conservative source. The paper's rate density is integrated over the
      whole domain, Q = sum(alphaDotEv V), because |grad(alpha)| is spread
      beyond the interface cells. This total is then removed only from
      interface cells (interfaceBand < alpha < 1 - interfaceBand), in
      proportion to the local rate density, and limited so that a (sub-)step
      takes at most maxCellFraction of a cell's liquid; what a full cell
      could not give is handed to the others. A pocket of full cells with
      no partly filled cell around it (late in drying, inside the packing)
      gives up its liquid from the cells that hold it. So the source is applied only
      at the interface, alpha stays bounded, and the drop loses liquid at the
      rate eq. 5 states.

Usage
    constant/evaporationProperties:
    \verbatim
    evaporationModel    diffusionControlled;

    diffusionControlledCoeffs
    {
        D                   2.07e-5;    // vapour diffusivity [m^2/s]
        cSurface            2.4;        // vapour conc. in the film [kg/m^3]
        // or: surfaceTemperature 423.15;  // [K], water Antoine law gives cSurface
        cInfinity           0;          // ambient vapour conc. [kg/m^3]
        nCurvatureSmoothing 8;
        interfaceBand       1e-3;
        maxCellFraction     0.5;
    }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        D           | diffusion coefficient [m^2/s], > 0   | yes |
        cSurface    | film concentration [kg/m^3], > cInfinity | yes, or surfaceTemperature |
        surfaceTemperature | film temperature [K] (273.16..647) | no |
        cInfinity   | ambient concentration [kg/m^3], >= 0 | yes |
        nCurvatureSmoothing | smoothing passes for kappa   | no  | 8
        interfaceBand | alpha band that receives the sink  | no  | 1e-3
        maxCellFraction | largest share of a cell's liquid per step | no | 0.5
    \endtable

SourceFiles
    diffusionControlled.C

\*---------------------------------------------------------------------------*/

#ifndef diffusionControlled_H
#define diffusionControlled_H

#include "evaporationModel.H"

namespace Foam
{
namespace evaporationModels
{

class diffusionControlled
:
    public evaporationModel
{
    // Private data

        //- Diffusion coefficient of the vapour [m^2/s]
        scalar D_;

        //- Vapour concentration in the evaporation film [kg/m^3]
        scalar cSurface_;

        //- Ambient vapour concentration [kg/m^3]
        scalar cInfinity_;

        //- Number of smoothing passes for the curvature
        label nCurvatureSmoothing_;

        //- Cells with band < alpha < 1 - band receive the source
        scalar interfaceBand_;

        //- Largest fraction of a cell's liquid one (sub-)step may remove
        scalar maxCellFraction_;

        //- Evaporation rate density after redistribution [1/s], > 0 removes
        scalarField rate_;

        //- Total volume rate requested by eq. 5 [m^3/s]
        scalar totalRate_;

        //- Largest normal speed of the evaporating interface [m/s]
        scalar maxInterfaceSpeed_;

        //- Smallest cell size (cube root of the volume) [m]
        scalar minCellSize_;

        //- Number of interface-band cells at the last correct() (global)
        label nBandCells_;


protected:

        virtual tmp<scalarField> calcSu(const scalar deltaT, scalar& volume);


public:

    TypeName("diffusionControlled");

    diffusionControlled
    (
        const IOdictionary& dict,
        const volScalarField& alpha1,
        const dimensionedScalar& rhoLiquid
    );

    virtual ~diffusionControlled() = default;


    // Member Functions

        //- Saturated water-vapour concentration [kg/m^3] at T [K]
        //  (Antoine's law, two ranges: 1-100 and 99-374 degC)
        static scalar waterSaturationConcentration(const scalar T);

        virtual bool active() const
        {
            return true;
        }

        //- Curvature of the interface [1/m], positive for a convex drop
        tmp<volScalarField> curvature() const;

        virtual void correct();

        virtual scalar maxDeltaT(const scalar maxCo) const;

        virtual bool interfaceLeft() const
        {
            return nBandCells_ > 0;
        }

        //- Total volume rate of eq. 5 at the last correct() [m^3/s]
        scalar totalRate() const
        {
            return totalRate_;
        }
};

} // End namespace evaporationModels
} // End namespace Foam

#endif
