// Momentum: interFoam's, plus the cloud's source (eq. 11, cloudCoupling): the
// implicit part (drag) in the matrix, the explicit part as a force density,
// which also enters the face fluxes of pEqn.H like gravity and surface
// tension so that the pressure equation balances it.
MRF.correctBoundaryVelocity(U);

fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  + MRF.DDt(rho, U)
  + turbulence->divDevRhoReff(rho, U)
 ==
    fvOptions(rho, U)
  + coupling.SU()
);

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        fvc::reconstruct
        (
            (
                surfaceTensionForce
              - ghf*fvc::snGrad(rho)
              - fvc::snGrad(p_rgh)
            ) * mesh.magSf()
        )
      + coupling.force()
    );

    fvOptions.correct(U);
}
