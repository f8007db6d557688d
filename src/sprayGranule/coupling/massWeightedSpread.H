/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Spread a cell force density (eq. 11: the coupling forces' reaction in a
    cell over its volume) over the cell and its face neighbours in
    proportion to their mass rho*V. The total force is kept exactly.

    Why: a particle cut by the liquid surface often sits in a cell that is
    mostly gas. The reaction of its capillary force (up to 2 pi r sigma)
    then accelerates gas of density 1 kg/m^3: 4.4e-7 N on a (33 um)^3 gas
    cell is 1e7 m/s^2, which drove m/s gas jets that blew a drying granule
    apart in the singleGranule case. The surface that pulls the particle is
    the liquid's, so the reaction goes where the mass is: with rho_l/rho_g
    = 1000 nearly all of it lands in the liquid cells next to the particle.
    With uniform density this is a plain 7-point average of the force.

    For each cell i with force F_i = f_i V_i and neighbourhood N(i) (i and
    its face neighbours, a symmetric relation):
        S_i = sum_{j in N(i)} rho_j V_j,   G_i = F_i/S_i,
        F'_j = rho_j V_j sum_{i in N(j)} G_i,
    so that sum_j F'_j = sum_i G_i S_i = sum_i F_i.

SourceFiles
    massWeightedSpread.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleMassWeightedSpread_H
#define sprayGranuleMassWeightedSpread_H

#include "volFields.H"

namespace Foam
{
namespace sprayGranule
{

//- Value of each cell plus the sum of its face neighbours' values
//  (processor and other coupled patches included)
template<class Type>
tmp<Field<Type>> neighbourhoodSum
(
    const GeometricField<Type, fvPatchField, volMesh>& vf
);

//- The cell masses rho V, with the neighbours' values on coupled patches
//  (processor, cyclic) for the neighbourhood sums
tmp<volScalarField> cellMass(const volScalarField& rho, const word& name);

//- Spread the force density f [N/m^3] by mass over each cell and its face
//  neighbours, keeping the total force; returns the new force density
tmp<volVectorField> massWeightedSpread
(
    const volVectorField& f,
    const volScalarField& rho
);

} // End namespace sprayGranule
} // End namespace Foam

#endif
