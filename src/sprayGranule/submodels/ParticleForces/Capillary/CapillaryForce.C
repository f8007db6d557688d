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
#include "volPointInterpolation.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

template<class CloudType>
const Foam::Enum<typename Foam::CapillaryForce<CloudType>::gradientMethod>
Foam::CapillaryForce<CloudType>::gradientMethodNames
({
    { gradientMethod::consistent, "consistent" },
    { gradientMethod::interpolated, "interpolated" },
});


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

    // No solver owns it: a frozen interface read once from the start time
    // (kinematic-only runs; by the first evolve() the time has moved on)
    const Time& runTime = mesh.time();
    IOobject io
    (
        alphaName_,
        runTime.timeName(runTime.startTime().value()),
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
        << " from time " << io.instance() << endl;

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
    gradient_
    (
        gradientMethodNames.getOrDefault
        (
            "gradient",
            this->coeffs(),
            gradientMethod::consistent
        )
    ),
    interpolationScheme_
    (
        this->coeffs().template lookupOrDefault<word>
        (
            "interpolationScheme",
            "cellPoint"
        )
    ),
    alphaPtr_(nullptr),
    alphaPointPtr_(nullptr),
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
        << " N/m, gradient " << gradientMethodNames[gradient_]
        << ", equilibrium depth r cos(theta) = "
        << std::cos(theta_) << " r" << endl;
}


template<class CloudType>
Foam::CapillaryForce<CloudType>::CapillaryForce(const CapillaryForce& cf)
:
    ParticleForce<CloudType>(cf),
    alphaName_(cf.alphaName_),
    theta_(cf.theta_),
    sigma_(cf.sigma_),
    gradient_(cf.gradient_),
    interpolationScheme_(cf.interpolationScheme_),
    alphaPtr_(nullptr),
    alphaPointPtr_(nullptr),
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
        alphaPtr_ = &alpha;

        if (gradient_ == gradientMethod::consistent)
        {
            // The point values cellPoint interpolates between; alpha
            // changes every time step, so rebuild them every time
            alphaPointPtr_.reset
            (
                volPointInterpolation::New(mesh).interpolate(alpha).ptr()
            );
            return;
        }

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
        alphaPtr_ = nullptr;
        alphaPointPtr_.clear();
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
void Foam::CapillaryForce<CloudType>::alphaAndGradient
(
    const typename CloudType::parcelType& p,
    scalar& alphaP,
    vector& gradAlphaP
) const
{
    const barycentric& w = p.coordinates();
    const tetIndices tetIs = p.currentTetIndices();

    if (gradient_ == gradientMethod::interpolated)
    {
        alphaP = alphaInterpPtr_().interpolate(w, tetIs);
        gradAlphaP = gradAlphaInterpPtr_().interpolate(w, tetIs);
        return;
    }

    // cellPoint's linear alpha in the tet (cell centre a, face points
    // b, c, d) and its gradient: (b-a, c-a, d-a) grad = (fb-fa, fc-fa, fd-fa)
    const fvMesh& mesh = this->mesh();
    const triFace tri(tetIs.faceTriIs(mesh));
    const pointScalarField& alphaPoint = alphaPointPtr_();

    const scalar fa = (*alphaPtr_)[tetIs.cell()];
    const scalar fb = alphaPoint[tri[0]];
    const scalar fc = alphaPoint[tri[1]];
    const scalar fd = alphaPoint[tri[2]];

    alphaP = fa*w[0] + fb*w[1] + fc*w[2] + fd*w[3];

    const tetPointRef tet(tetIs.tet(mesh));
    const tensor edges(tet.b() - tet.a(), tet.c() - tet.a(), tet.d() - tet.a());

    // A flat (degenerate) tet has no gradient: no force rather than noise
    const scalar scale = magSqr(tet.b() - tet.a());
    if (mag(det(edges)) > 1e-9*scale*Foam::sqrt(scale))
    {
        gradAlphaP = inv(edges) & vector(fb - fa, fc - fa, fd - fa);
    }
    else
    {
        gradAlphaP = Zero;
    }
}


template<class CloudType>
Foam::scalar Foam::CapillaryForce<CloudType>::depth
(
    const typename CloudType::parcelType& p,
    vector& nHat
) const
{
    scalar alphaP = 0;
    vector gradAlphaP = Zero;
    alphaAndGradient(p, alphaP, gradAlphaP);

    const scalar magGradAlphaP = mag(gradAlphaP);
    nHat = (magGradAlphaP > VSMALL ? gradAlphaP/magGradAlphaP : Zero);

    return contactLaws::capillaryDepth(alphaP, magGradAlphaP);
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

    vector nHat;
    const scalar r = 0.5*p.d();
    const scalar d = depth(p, nHat);

    // A finite depth within the particle implies |grad alpha| > 0
    if (contactLaws::capillaryCuts(r, d))
    {
        value.Su() = contactLaws::capillaryForce(r, sigma_, theta_, d, nHat);
    }

    return value;
}


// ************************************************************************* //
