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
#include "localIOdictionary.H"

// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * * //

namespace Foam
{

//- The body's motion in the time directories, read back on a restart
class liquidFrameDragState
:
    public localIOdictionary
{
    const vector& U_;
    const vector& Omega_;

public:

    liquidFrameDragState
    (
        const IOobject& io,
        const vector& U,
        const vector& Omega
    )
    :
        localIOdictionary(io),
        U_(U),
        Omega_(Omega)
    {}

    //- To 17 digits: a restart continues bit for bit
    virtual bool writeData(Ostream& os) const
    {
        dictionary& d = const_cast<liquidFrameDragState&>(*this);
        d.set("U", U_);
        d.set("Omega", Omega_);
        const int precision = os.precision(17);
        const bool ok = localIOdictionary::writeData(os);
        os.precision(precision);
        return ok;
    }
};

} // End namespace Foam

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
    frame_
    (
        sprayGranule::readChoiceOrDefault
        (
            this->coeffs(), "frame", {"fixed", "body", "fluid"}, "fixed"
        )
    ),
    frameBody_(frame_ == "body"),
    body_(),
    bodyU_(Zero),
    bodyOmega_(Zero),
    statePtr_(),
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

    if (frameBody_)
    {
        // The body's motion of the start time, if the run restarts
        const Time& runTime = mesh.time();
        liquidFrameDragState* s = new liquidFrameDragState
        (
            IOobject
            (
                "liquidFrameDragState",
                runTime.timeName(),
                fileName("uniform")/CloudType::prefix/owner.name(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            bodyU_,
            bodyOmega_
        );
        statePtr_.reset(s);
        if (s->found("U"))
        {
            bodyU_ = s->get<vector>("U");
            bodyOmega_ = s->get<vector>("Omega");
        }
    }

    Info<< "    liquidFrameDrag: 6 pi mu_d r f in the liquid's frame ("
        << (
               frameBody_ ? "its own rigid body"
             : frame_ == "fluid" ? "the VoF liquid's rigid motion"
             : "at rest"
           )
        << "), mu_d = " << mu_ << " Pa s, rho_l = " << rhoL_ << " kg/m^3"
        << endl;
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
    frame_(df.frame_),
    frameBody_(df.frameBody_),
    body_(df.body_),
    bodyU_(df.bodyU_),
    bodyOmega_(df.bodyOmega_),
    statePtr_(),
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
        if (contactLaws::capillaryDepthKnown(d))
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
        const volScalarField& alpha =
            this->mesh().template lookupObject<volScalarField>(alphaName_);
        body_ =
            frame_ == "fixed"
          ? liquidBody()
          : frameBody_
          ? liquidBody(alpha, rhoL_, bodyU_, bodyOmega_)
          : liquidBody(alpha, rhoL_, this->owner().U());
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
