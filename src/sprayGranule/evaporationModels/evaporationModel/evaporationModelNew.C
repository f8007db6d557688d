/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "evaporationModel.H"
#include "fvMesh.H"
#include "Time.H"

Foam::autoPtr<Foam::evaporationModel> Foam::evaporationModel::New
(
    const volScalarField& alpha1,
    const dimensionedScalar& rhoLiquid
)
{
    // Registered on the mesh: the models keep a reference to it
    IOdictionary* dictPtr = new IOdictionary
    (
        IOobject
        (
            "evaporationProperties",
            alpha1.time().constant(),
            alpha1.mesh(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            true
        )
    );
    dictPtr->store();
    const IOdictionary& dict = *dictPtr;

    const word modelType(dict.get<word>("evaporationModel"));

    Info<< "Selecting evaporation model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "evaporationModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<evaporationModel>(cstrIter()(dict, alpha1, rhoLiquid));
}
