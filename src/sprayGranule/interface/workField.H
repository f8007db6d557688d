/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Work fields of the interface functions: not read, written or
    registered (several may exist at once under the same name).

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleWorkField_H
#define sprayGranuleWorkField_H

#include "volFields.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

//- The IOobject of a work field
inline IOobject workObject(const fvMesh& mesh, const word& name)
{
    return IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
}

//- A work field of zeros [dims]: not read, written or registered, zero
//  gradient at walls, the neighbours' values across coupled patches once
//  its boundary conditions are corrected
template<class Type>
inline tmp<GeometricField<Type, fvPatchField, volMesh>> workField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims
)
{
    return tmp<GeometricField<Type, fvPatchField, volMesh>>::New
    (
        workObject(mesh, name),
        mesh,
        dimensioned<Type>(dims, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
}

} // End namespace sprayGranule
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
