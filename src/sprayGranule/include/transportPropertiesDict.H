/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Function
    Foam::sprayGranule::transportPropertiesDict

Description
    The VoF mixture's constant/transportProperties, for submodels that take
    sigma or a phase's density and viscosity from it: the registered
    IOdictionary (the solver's mixture), or the file read into storage when
    nothing is registered (kinematic-only drivers); nullptr if neither.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleTransportPropertiesDict_H
#define sprayGranuleTransportPropertiesDict_H

#include "IOdictionary.H"
#include "fvMesh.H"
#include "Time.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

inline const IOdictionary* transportPropertiesDict
(
    const fvMesh& mesh,
    autoPtr<IOdictionary>& storage
)
{
    const IOdictionary* tpPtr =
        mesh.findObject<IOdictionary>("transportProperties");
    if (tpPtr)
    {
        return tpPtr;
    }
    IOobject io
    (
        "transportProperties",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        storage.reset(new IOdictionary(io));
        return storage.get();
    }
    return nullptr;
}


//- The liquid phase's sub-dictionary of transportProperties for the volume
//  fraction alphaName (alpha.<phase> -> <phase> { rho; nu; }), and its
//  density; FatalIOError on errorDict (the asking model's dictionary,
//  keyword 'alpha') if there is none
inline const dictionary& phaseDict
(
    const fvMesh& mesh,
    const word& alphaName,
    const dictionary& errorDict,
    autoPtr<IOdictionary>& storage
)
{
    const IOdictionary* tpPtr = transportPropertiesDict(mesh, storage);
    const word phase(IOobject::group(alphaName));
    if (!tpPtr || !tpPtr->isDict(phase))
    {
        FatalIOErrorInFunction(errorDict)
            << "Entry 'alpha' = " << alphaName << " in " << errorDict.name()
            << ": no phase '" << phase << "' in "
            << (tpPtr ? tpPtr->objectPath() : fileName("constant/transportProperties"))
            << " to take the liquid's rho (and nu) from" << exit(FatalIOError);
    }
    return tpPtr->subDict(phase);
}

//- The density [kg/m^3] of a phase's dictionary, checked > 0
inline scalar phaseDensity(const dictionary& phase)
{
    const scalar rho = dimensionedScalar("rho", dimDensity, phase).value();
    if (!(rho > 0))
    {
        FatalIOErrorInFunction(phase)
            << "Entry 'rho' = " << rho << " in " << phase.name()
            << " is out of range." << nl << "    Required: rho > 0"
            << exit(FatalIOError);
    }
    return rho;
}

} // End namespace sprayGranule
} // End namespace Foam

#endif

// ************************************************************************* //
