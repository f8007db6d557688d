/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "diffusionControlled.H"
#include "addToRunTimeSelectionTable.H"
#include "checkedRead.H"
#include "interfaceCurvature.H"
#include "fvc.H"
#include "surfaceInterpolate.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace evaporationModels
{
    defineTypeNameAndDebug(diffusionControlled, 0);
    addToRunTimeSelectionTable(evaporationModel, diffusionControlled, dictionary);
}
}


Foam::scalar
Foam::evaporationModels::diffusionControlled::waterSaturationConcentration
(
    const scalar T
)
{
    // Antoine coefficients for water, p in mmHg, T in degC
    const scalar TC = T - 273.15;
    const bool low = TC < 100;
    const scalar A = low ? 8.07131 : 8.14019;
    const scalar B = low ? 1730.63 : 1810.94;
    const scalar C = low ? 233.426 : 244.485;
    const scalar pSat = 133.322*std::pow(10.0, A - B/(C + TC));   // [Pa]

    const scalar Mw = 18.015e-3;    // molar mass of water [kg/mol]
    const scalar Ru = 8.314462618;  // gas constant [J/(mol K)]
    return pSat*Mw/(Ru*T);
}


Foam::evaporationModels::diffusionControlled::diffusionControlled
(
    const IOdictionary& dict,
    const volScalarField& alpha1,
    const dimensionedScalar& rhoLiquid
)
:
    evaporationModel(dict, alpha1, rhoLiquid),
    D_(0),
    cSurface_(0),
    cInfinity_(0),
    nCurvatureSmoothing_(8),
    interfaceBand_(1e-3),
    maxCellFraction_(0.5),
    rate_(alpha1.size(), Zero),
    totalRate_(0),
    maxInterfaceSpeed_(0),
    minCellSize_(gMin(cbrt(alpha1.mesh().V().field()))),
    nBandCells_(1)
{
    if (!dict.isDict(typeName + "Coeffs"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing sub-dictionary '" << typeName << "Coeffs' in "
            << dict.name() << exit(FatalIOError);
    }
    const dictionary& coeffs = dict.subDict(typeName + "Coeffs");

    using namespace sprayGranule;

    D_ = readPositive(coeffs, "D");
    cInfinity_ = readNonNegative(coeffs, "cInfinity");

    if (coeffs.found("cSurface"))
    {
        cSurface_ = readNonNegative(coeffs, "cSurface");
    }
    else if (coeffs.found("surfaceTemperature"))
    {
        const scalar T = readScalarInRange
        (
            coeffs, "surfaceTemperature", 273.16, true, 647.0, true,
            "273.16 <= surfaceTemperature <= 647 K (liquid water)"
        );
        cSurface_ = waterSaturationConcentration(T);
        Info<< "    cSurface = " << cSurface_ << " kg/m^3 from water's"
            << " saturation pressure at " << T << " K" << endl;
    }
    else
    {
        FatalIOErrorInFunction(coeffs)
            << "Missing entry 'cSurface' (or 'surfaceTemperature') in "
            << "dictionary " << coeffs.name() << exit(FatalIOError);
    }

    if (!(cSurface_ > cInfinity_))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'cSurface' = " << cSurface_ << " must exceed "
            << "'cInfinity' = " << cInfinity_ << " in dictionary "
            << coeffs.name() << nl
            << "    (a drop whose film is not above ambient does not dry;"
            << " use evaporationModel none)" << exit(FatalIOError);
    }

    // The curvature is always alpha's smoothed one (interfaceCurvature.H);
    // nCurvatureSmoothing 0 gives alpha's own
    if (coeffs.found("curvature", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'curvature' in dictionary " << coeffs.name()
            << " is no longer read: the curvature is alpha's smoothed one;"
            << " set nCurvatureSmoothing (0: alpha's own)"
            << exit(FatalIOError);
    }

    nCurvatureSmoothing_ = readLabelInRangeOrDefault
    (
        coeffs, "nCurvatureSmoothing", 8, 0, 20,
        "whole number 0 <= nCurvatureSmoothing <= 20"
    );
    interfaceBand_ = readScalarInRangeOrDefault
    (
        coeffs, "interfaceBand", 1e-3, 0, true, 0.5, false,
        "0 <= interfaceBand < 0.5"
    );
    maxCellFraction_ = readScalarInRangeOrDefault
    (
        coeffs, "maxCellFraction", 0.5, 0, false, 1, true,
        "0 < maxCellFraction <= 1"
    );

    const scalar rho = rhoLiquid_.value();
    Info<< "    d^2-law constant 2 D (cSurface - cInfinity)/rho_l = "
        << 2*D_*(cSurface_ - cInfinity_)/rho << " m^2/s" << endl;
}


Foam::tmp<Foam::volScalarField>
Foam::evaporationModels::diffusionControlled::curvature() const
{
    return sprayGranule::smoothedCurvature(alpha1_, nCurvatureSmoothing_);
}


void Foam::evaporationModels::diffusionControlled::correct()
{
    evaporationModel::correct();

    const fvMesh& mesh = alpha1_.mesh();
    const scalarField& V = mesh.V().field();
    const scalarField& alpha = alpha1_.primitiveField();

    const tmp<volScalarField> tkappa(curvature());
    const scalarField& kappa = tkappa().primitiveField();
    const scalarField magGradAlpha(mag(fvc::grad(alpha1_))().primitiveField());

    // Rate density of eq. 5 [1/s], positive = liquid removed
    const scalar coeff =
        0.5*D_*(cSurface_ - cInfinity_)/rhoLiquid_.value();
    const scalarField rateEq5(coeff*kappa*magGradAlpha);

    totalRate_ = gSum(rateEq5*V);

    // Restrict to interface cells, keeping the total of eq. 5
    scalarField bandRate(rateEq5);
    nBandCells_ = 0;
    forAll(bandRate, celli)
    {
        if (alpha[celli] <= interfaceBand_ || alpha[celli] >= 1 - interfaceBand_)
        {
            bandRate[celli] = 0;
        }
        else
        {
            ++nBandCells_;
        }
    }
    reduce(nBandCells_, sumOp<label>());
    scalar bandTotal = gSum(bandRate*V);

    // A pocket of full cells with no partly filled cell around it (seen
    // late in drying, inside the packing) has no band cell but does have
    // |grad(alpha)|: take the liquid from the cells that hold it
    if (!(bandTotal > SMALL*mag(totalRate_)) && totalRate_ > 0)
    {
        nBandCells_ = 0;
        forAll(bandRate, celli)
        {
            if (alpha[celli] > interfaceBand_ && rateEq5[celli] > 0)
            {
                bandRate[celli] = rateEq5[celli];
                ++nBandCells_;
            }
        }
        reduce(nBandCells_, sumOp<label>());
        bandTotal = gSum(bandRate*V);
    }

    if (bandTotal > SMALL*mag(totalRate_) && bandTotal > VSMALL)
    {
        rate_ = (totalRate_/bandTotal)*bandRate;
    }
    else
    {
        rate_ = Zero;
    }

    // The interface moves at the normal speed rate/|grad(alpha)|
    maxInterfaceSpeed_ = 0;
    forAll(rate_, celli)
    {
        if (rate_[celli] != 0)
        {
            maxInterfaceSpeed_ = max
            (
                maxInterfaceSpeed_,
                mag(rateEq5[celli])/max(magGradAlpha[celli], SMALL)
            );
        }
    }
    reduce(maxInterfaceSpeed_, maxOp<scalar>());

    if (debug)
    {
        // Against a sphere of the same liquid volume: area 4 pi R^2 and
        // curvature 2/R (the d^2-law's assumptions)
        const scalar area = gSum(magGradAlpha*V);
        const scalar R = cbrt(3*liquidVolume()/(4*constant::mathematical::pi));
        Info<< "diffusionControlled: total rate " << totalRate_
            << " m^3/s, interface-band share " << bandTotal/max(totalRate_, VSMALL)
            << ", sum|grad(alpha)|V/(4 pi R^2) = "
            << area/(4*constant::mathematical::pi*sqr(R))
            << ", mean kappa R/2 = "
            << gSum(kappa*magGradAlpha*V)/max(area, VSMALL)*R/2 << endl;
    }
}


Foam::scalar Foam::evaporationModels::diffusionControlled::maxDeltaT
(
    const scalar maxCo
) const
{
    return maxInterfaceSpeed_ > 0
      ? maxCo*minCellSize_/maxInterfaceSpeed_
      : GREAT;
}


Foam::tmp<Foam::scalarField>
Foam::evaporationModels::diffusionControlled::calcSu
(
    const scalar deltaT,
    scalar& volume
)
{
    const fvMesh& mesh = alpha1_.mesh();
    const scalarField& V = mesh.V().field();
    const scalarField& alpha = alpha1_.primitiveField();

    // Largest removal (and gain, where the curvature is concave) a cell
    // can take in this step while alpha stays within [0, 1]
    const scalarField capOut(maxCellFraction_*max(alpha, scalar(0))/deltaT);
    const scalarField capIn(maxCellFraction_*max(1 - alpha, scalar(0))/deltaT);

    scalarField wanted(rate_);
    scalarField applied(alpha.size(), Zero);
    const scalar target = gSum(rate_*V);
    scalar got = 0;

    for (label iter = 0; iter < 20; ++iter)
    {
        forAll(applied, celli)
        {
            applied[celli] =
                wanted[celli] > 0
              ? min(wanted[celli], capOut[celli])
              : max(wanted[celli], -capIn[celli]);
        }
        got = gSum(applied*V);

        const scalar deficit = target - got;
        if (mag(deficit) <= 1e-12*mag(target) + VSMALL)
        {
            break;
        }

        // Hand what the limited cells could not give to those with room
        scalar free = 0;
        forAll(applied, celli)
        {
            if (wanted[celli] > 0 && applied[celli] < capOut[celli])
            {
                free += applied[celli]*V[celli];
            }
        }
        reduce(free, sumOp<scalar>());
        if (free <= VSMALL)
        {
            break;
        }
        const scalar scale = 1 + deficit/free;
        forAll(wanted, celli)
        {
            if (wanted[celli] > 0 && applied[celli] < capOut[celli])
            {
                wanted[celli] *= scale;
            }
        }
    }

    volume = got*deltaT;

    return tmp<scalarField>::New(-applied);
}
