/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "LiquidFrameDragForce.H"
#include "CapillaryForce.H"
#include "StokesDragForce.H"
#include "capillaryLaw.H"
#include "checkedRead.H"
#include "transportPropertiesDict.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::LiquidFrameDragForce<CloudType>::LiquidFrameDragForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    // Given as a word (every default) or as a dictionary of coefficients
    ParticleForce<CloudType>
    (
        owner, mesh, dict, typeName, dict.dictName() == typeName
    ),
    alphaName_
    (
        this->coeffs().template getOrDefault<word>("alpha", "alpha.water")
    ),
    rhoL_(0),
    mu_(0),
    body_(),
    capPtr_(nullptr),
    checked_(false)
{
    // The liquid phase of the mixture: alpha.<phase> -> <phase> { rho; nu; }
    autoPtr<IOdictionary> tpRead;
    const dictionary& phaseDict =
        sprayGranule::phaseDict(mesh, alphaName_, this->coeffs(), tpRead);
    rhoL_ = sprayGranule::phaseDensity(phaseDict);
    mu_ =
        this->coeffs().found("mu")
      ? sprayGranule::readPositive(this->coeffs(), "mu")
      : rhoL_*dimensionedScalar("nu", dimViscosity, phaseDict).value();

    Info<< "    liquidFrameDrag: 6 pi mu_d r f in the liquid's frame, mu_d = "
        << mu_ << " Pa s, rho_l = " << rhoL_ << " kg/m^3" << endl;
}


template<class CloudType>
Foam::LiquidFrameDragForce<CloudType>::LiquidFrameDragForce
(
    const LiquidFrameDragForce& df
)
:
    ParticleForce<CloudType>(df),
    alphaName_(df.alphaName_),
    rhoL_(df.rhoL_),
    mu_(df.mu_),
    body_(df.body_),
    capPtr_(nullptr),
    checked_(false)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::LiquidFrameDragForce<CloudType>::checkForces() const
{
    if (checked_)
    {
        return;
    }
    checked_ = true;
    const auto& forces = this->owner().forces();
    forAll(forces, fi)
    {
        if (isA<StokesDragForce<CloudType>>(forces[fi]))
        {
            FatalIOErrorInFunction(this->coeffs())
                << "particleForces in " << this->coeffs().name()
                << " hold both liquidFrameDrag and stokesDrag: the particle"
                << " would feel two drags. Keep one." << exit(FatalIOError);
        }
        const auto* cap =
            dynamic_cast<const CapillaryForce<CloudType>*>(&forces[fi]);
        if (cap)
        {
            capPtr_ = cap;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::LiquidFrameDragForce<CloudType>::immersedFraction
(
    const typename CloudType::parcelType& p
) const
{
    checkForces();
    if (capPtr_)
    {
        vector n;
        const scalar d = capPtr_->depth(p, n);
        if (mag(d) < 0.5*GREAT)
        {
            return contactLaws::immersedFraction(0.5*p.d(), d);
        }
        return d > 0 ? 1 : 0;
    }
    return min(max(p.alpha(), scalar(0)), scalar(1));
}


template<class CloudType>
void Foam::LiquidFrameDragForce<CloudType>::cacheFields(const bool store)
{
    if (store)
    {
        checkForces();
        body_ = liquidBody
        (
            this->mesh().template lookupObject<volScalarField>(alphaName_),
            rhoL_,
            this->owner().U()
        );
    }
}


template<class CloudType>
Foam::forceSuSp Foam::LiquidFrameDragForce<CloudType>::calcCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    forceSuSp value(Zero);

    // F = Sp (U_body - v) = Su + Sp (Uc - v): 6 pi mu r = 3 pi mu d
    value.Sp() =
        3*constant::mathematical::pi*mu_*p.d()*immersedFraction(p);
    value.Su() = value.Sp()*(body_.velocity(p.position()) - td.Uc());

    return value;
}


// ************************************************************************* //
