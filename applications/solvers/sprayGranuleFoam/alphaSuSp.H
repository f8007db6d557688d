// Sources of the alpha equation (included by VoF/alphaEqn.H). Only an
// explicit Su: the evaporation source of eq. 5, limited per cell so alpha
// stays within [0, 1] and removed exactly (Su*V*dt) from the liquid volume.
zeroField Sp;

const volScalarField::Internal& Su = evaporation->Su(runTime.deltaTValue());

// A field, not zeroField: Su + zeroField has no operator() (alphaEqn.H)
const volScalarField::Internal divU
(
    IOobject("divU", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimless/dimTime, Zero)
);
