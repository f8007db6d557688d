/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "CapillaryForce.H"
#include "capillaryForce.H"
#include "checkedRead.H"
#include "fvcGrad.H"
#include "IOdictionary.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::word Foam::CapillaryForce<CloudType>::gradAlphaName() const
{
    return IOobject::groupName("capillaryForce:grad", alphaName_);
}


template<class CloudType>
const Foam::volScalarField& Foam::CapillaryForce<CloudType>::alpha() const
{
    const fvMesh& mesh = this->mesh();

    const volScalarField* ptr =
        mesh.template findObject<volScalarField>(alphaName_);
    if (ptr)
    {
        return *ptr;
    }

    // No solver owns it: a frozen interface read once (kinematic-only runs)
    IOobject io
    (
        alphaName_,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (!io.typeHeaderOk<volScalarField>(true))
    {
        FatalIOErrorInFunction(this->coeffs())
            << "The capillary force needs the liquid volume fraction '"
            << alphaName_ << "' (keyword 'alpha' in " << this->coeffs().name()
            << "), but no such field is registered and there is no file "
            << io.objectPath() << nl
            << "    Set 'alpha' to the VoF field of the liquid phase"
            << " (alpha.<liquid phase> of transportProperties)." << nl
            << exit(FatalIOError);
    }

    Info<< "    capillary: reading the frozen field " << alphaName_
        << " from time " << mesh.time().timeName() << endl;

    volScalarField* alphaPtr = new volScalarField(io, mesh);
    alphaPtr->store();
    return *alphaPtr;
}


template<class CloudType>
Foam::scalar Foam::CapillaryForce<CloudType>::readTheta() const
{
    const scalar thetaDeg = sprayGranule::readScalarInRange
    (
        this->coeffs(), "theta", 0, false, 180, false,
        "0 < theta < 180 (contact angle in degrees)"
    );
    return degToRad(thetaDeg);
}


template<class CloudType>
Foam::scalar Foam::CapillaryForce<CloudType>::readSigma() const
{
    const dictionary& coeffs = this->coeffs();
    if (coeffs.found("sigma"))
    {
        return sprayGranule::readPositive(coeffs, "sigma");
    }

    // The VoF's own surface tension: the mixture is the registered
    // IOdictionary "transportProperties"; read the file if nothing is
    // registered (kinematic-only solvers)
    const fvMesh& mesh = this->mesh();
    const IOdictionary* tpPtr =
        mesh.template findObject<IOdictionary>("transportProperties");

    autoPtr<IOdictionary> tpRead;
    if (!tpPtr)
    {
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
            tpRead.reset(new IOdictionary(io));
            tpPtr = tpRead.get();
        }
    }

    if (!tpPtr || !tpPtr->found("sigma"))
    {
        FatalIOErrorInFunction(coeffs)
            << "No 'sigma' in " << coeffs.name() << " and no 'sigma' in "
            << (tpPtr ? tpPtr->objectPath() : fileName("constant/transportProperties"))
            << " to take it from." << nl
            << "    Give 'sigma' [N/m] (> 0) in either." << nl
            << exit(FatalIOError);
    }

    const dictionary* sigmaDictPtr = tpPtr;
    if (tpPtr->isDict("sigma"))
    {
        // sigma { type constant; sigma ...; } of surfaceTensionModel::New
        sigmaDictPtr = &tpPtr->subDict("sigma");
        const word type
        (
            sigmaDictPtr->template lookupOrDefault<word>("type", "constant")
        );
        if (type != "constant")
        {
            FatalIOErrorInFunction(*sigmaDictPtr)
                << "Surface tension model '" << type << "' in "
                << sigmaDictPtr->name() << ": only a constant sigma can be"
                << " used by the capillary force." << nl
                << "    Give 'sigma' [N/m] in " << coeffs.name() << nl
                << exit(FatalIOError);
        }
    }

    const dimensionedScalar sigma
    (
        "sigma",
        dimMass/sqr(dimTime),
        *sigmaDictPtr
    );
    if (!(sigma.value() > 0))
    {
        FatalIOErrorInFunction(*sigmaDictPtr)
            << "Entry 'sigma' = " << sigma.value() << " in "
            << sigmaDictPtr->name() << " is out of range." << nl
            << "    Required: sigma > 0 [N/m]" << nl
            << exit(FatalIOError);
    }
    return sigma.value();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CapillaryForce<CloudType>::CapillaryForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, true),
    alphaName_
    (
        this->coeffs().template lookupOrDefault<word>("alpha", "alpha.water")
    ),
    theta_(readTheta()),
    sigma_(readSigma()),
    interpolationScheme_
    (
        this->coeffs().template lookupOrDefault<word>
        (
            "interpolationScheme",
            "cellPoint"
        )
    ),
    alphaInterpPtr_(nullptr),
    gradAlphaInterpPtr_(nullptr)
{
    // Fail now, not at the first evolve(), when the field cannot be found.
    // The field itself is fetched in cacheFields: a solver may construct
    // the cloud before the VoF mixture registers alpha.
    const bool registered =
        mesh.template foundObject<volScalarField>(alphaName_);
    if
    (
        !registered
     && !IOobject
        (
            alphaName_, mesh.time().timeName(), mesh, IOobject::MUST_READ
        ).typeHeaderOk<volScalarField>(true)
    )
    {
        alpha();
    }

    Info<< "    capillary force (eq. 14): alpha " << alphaName_
        << ", theta " << radToDeg(theta_) << " deg, sigma " << sigma_
        << " N/m, equilibrium depth r cos(theta) = "
        << std::cos(theta_) << " r" << endl;
}


template<class CloudType>
Foam::CapillaryForce<CloudType>::CapillaryForce(const CapillaryForce& cf)
:
    ParticleForce<CloudType>(cf),
    alphaName_(cf.alphaName_),
    theta_(cf.theta_),
    sigma_(cf.sigma_),
    interpolationScheme_(cf.interpolationScheme_),
    alphaInterpPtr_(nullptr),
    gradAlphaInterpPtr_(nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CapillaryForce<CloudType>::cacheFields(const bool store)
{
    const fvMesh& mesh = this->mesh();
    const word gName(gradAlphaName());

    if (store)
    {
        const volScalarField& alpha = this->alpha();

        volVectorField* gradPtr =
            mesh.template getObjectPtr<volVectorField>(gName);
        if (gradPtr)
        {
            *gradPtr = fvc::grad(alpha);
        }
        else
        {
            gradPtr = new volVectorField(gName, fvc::grad(alpha));
            gradPtr->store();
        }

        // cellPoint builds its point field on construction: rebuild the
        // interpolators every time step, alpha changes
        alphaInterpPtr_.reset
        (
            interpolation<scalar>::New(interpolationScheme_, alpha).ptr()
        );
        gradAlphaInterpPtr_.reset
        (
            interpolation<vector>::New(interpolationScheme_, *gradPtr).ptr()
        );
    }
    else
    {
        alphaInterpPtr_.clear();
        gradAlphaInterpPtr_.clear();

        volVectorField* gradPtr =
            mesh.template getObjectPtr<volVectorField>(gName);
        if (gradPtr)
        {
            gradPtr->checkOut();
        }
    }
}


template<class CloudType>
Foam::forceSuSp Foam::CapillaryForce<CloudType>::calcCoupled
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

    const barycentric& coords = p.coordinates();
    const tetIndices tetIs = p.currentTetIndices();

    const scalar alphaP = alphaInterpPtr_().interpolate(coords, tetIs);
    const vector gradAlphaP = gradAlphaInterpPtr_().interpolate(coords, tetIs);
    const scalar magGradAlphaP = mag(gradAlphaP);

    const scalar r = 0.5*p.d();
    const scalar d = contactLaws::capillaryDepth(alphaP, magGradAlphaP);

    // A finite depth within the particle implies |grad alpha| > 0
    if (contactLaws::capillaryCuts(r, d))
    {
        value.Su() = contactLaws::capillaryForce
        (
            r, sigma_, theta_, d, gradAlphaP/magGradAlphaP
        );
    }

    return value;
}


// ************************************************************************* //
