/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "evaporationModel.H"
#include "fvMesh.H"
#include "Time.H"

namespace Foam
{
    defineTypeNameAndDebug(evaporationModel, 0);
    defineRunTimeSelectionTable(evaporationModel, dictionary);
}


Foam::evaporationModel::evaporationModel
(
    const IOdictionary& dict,
    const volScalarField& alpha1,
    const dimensionedScalar& rhoLiquid
)
:
    alpha1_(alpha1),
    rhoLiquid_(rhoLiquid),
    dict_(dict),
    state_
    (
        IOobject
        (
            "evaporationState",
            alpha1.time().timeName(),
            "uniform",
            alpha1.mesh(),
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        )
    ),
    initialLiquidVolume_(liquidVolume()),
    evaporatedVolume_(0)
{
    // A restart continues the bookkeeping of the run it restarts
    state_.readIfPresent("initialLiquidVolume", initialLiquidVolume_);
    state_.readIfPresent("evaporatedVolume", evaporatedVolume_);
    state_.set("initialLiquidVolume", initialLiquidVolume_);
    state_.set("evaporatedVolume", evaporatedVolume_);
}


Foam::scalar Foam::evaporationModel::liquidVolume() const
{
    return gSum(alpha1_.primitiveField()*alpha1_.mesh().V().field());
}


Foam::tmp<Foam::scalarField>
Foam::evaporationModel::calcSu(const scalar, scalar& volume)
{
    volume = 0;
    return tmp<scalarField>::New(alpha1_.size(), Zero);
}


void Foam::evaporationModel::correct()
{
    SuCache_.clear();
    stepVolumes_.clear();
}


const Foam::volScalarField::Internal&
Foam::evaporationModel::Su(const scalar deltaT)
{
    const label key = alpha1_.time().timeIndex();

    auto iter = SuCache_.cfind(key);
    if (iter.found())
    {
        return **iter;
    }

    scalar volume = 0;
    tmp<scalarField> tSu(calcSu(deltaT, volume));

    volScalarField::Internal* SuPtr = new volScalarField::Internal
    (
        IOobject("evaporationSu", alpha1_.time().timeName(), alpha1_.mesh()),
        alpha1_.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    );
    SuPtr->field() = tSu;
    SuCache_.set(key, SuPtr);
    stepVolumes_.set(key, volume);

    return *SuPtr;
}


void Foam::evaporationModel::report()
{
    scalar stepVolume = 0;
    forAllConstIters(stepVolumes_, iter)
    {
        stepVolume += iter.val();
    }
    evaporatedVolume_ += stepVolume;
    const scalar VLiquid = liquidVolume();
    const scalar balance =
        (initialLiquidVolume_ - evaporatedVolume_ - VLiquid)
       /max(initialLiquidVolume_, VSMALL);

    Info<< "Evaporation: liquid volume = " << VLiquid
        << " m^3, evaporated this step = " << stepVolume
        << ", in total = " << evaporatedVolume_
        << ", balance error = " << balance << endl;

    state_.set("initialLiquidVolume", initialLiquidVolume_);
    state_.set("evaporatedVolume", evaporatedVolume_);
    SuCache_.clear();
    stepVolumes_.clear();
}
