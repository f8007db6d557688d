/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "liquidBody.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liquidBody::liquidBody()
:
    M_(0),
    X_(Zero),
    I_(Zero),
    U_(Zero),
    Omega_(Zero)
{}


Foam::tmp<Foam::scalarField> Foam::liquidBody::setMassProperties
(
    const volScalarField& alpha,
    const scalar rhoL
)
{
    const fvMesh& mesh = alpha.mesh();
    const scalarField& V = mesh.V().field();
    const vectorField& C = mesh.C().primitiveField();
    tmp<scalarField> tm
    (
        new scalarField
        (
            rhoL*min(max(alpha.primitiveField(), scalar(0)), scalar(1))*V
        )
    );
    const scalarField& m = tm();

    M_ = gSum(m);
    if (M_ <= VSMALL)
    {
        return tmp<scalarField>(new scalarField());
    }
    X_ = gSum(m*C)/M_;
    const vectorField r(C - X_);
    I_ = gSum(m*(magSqr(r)*symmTensor::I - sqr(r)));
    return tm;
}


Foam::liquidBody::liquidBody
(
    const volScalarField& alpha,
    const scalar rhoL,
    const volVectorField& U
)
:
    liquidBody()
{
    const tmp<scalarField> tm(setMassProperties(alpha, rhoL));
    if (M_ <= VSMALL)
    {
        return;
    }
    const scalarField& m = tm();
    const vectorField r(alpha.mesh().C().primitiveField() - X_);
    const vectorField& Uc = U.primitiveField();
    U_ = gSum(m*Uc)/M_;
    const vector L(gSum(m*(r ^ Uc)));
    if (valid())
    {
        Omega_ = inv(I_) & L;
    }
}


Foam::liquidBody::liquidBody
(
    const volScalarField& alpha,
    const scalar rhoL,
    const vector& U,
    const vector& Omega
)
:
    liquidBody()
{
    setMassProperties(alpha, rhoL);
    if (M_ <= VSMALL)
    {
        return;
    }
    U_ = U;
    Omega_ = Omega;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::liquidBody::forceDensity
(
    const volScalarField& alpha,
    const scalar rhoL,
    const vector& F,
    const vector& T
) const
{
    const fvMesh& mesh = alpha.mesh();
    tmp<vectorField> tf(new vectorField(mesh.nCells(), Zero));
    if (!valid())
    {
        return tf;
    }
    const vector A(F/M_);
    const vector B(inv(I_) & T);
    const vectorField& C = mesh.C().primitiveField();
    const scalarField& a = alpha.primitiveField();
    vectorField& f = tf.ref();
    forAll(f, celli)
    {
        f[celli] =
            rhoL*min(max(a[celli], scalar(0)), scalar(1))
           *(A + (B ^ (C[celli] - X_)));
    }
    return tf;
}


// ************************************************************************* //
