/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "CapillaryForce.H"
#include "profiling.H"
#include "capillaryLaw.H"
#include "surfaceDistance.H"
#include "transportPropertiesDict.H"
#include "checkedRead.H"
#include "fvcGrad.H"
#include "IOdictionary.H"
#include "unitConversion.H"
#include "volPointInterpolation.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

template<class CloudType>
const Foam::Enum<typename Foam::CapillaryForce<CloudType>::depthMethod>
Foam::CapillaryForce<CloudType>::depthMethodNames
({
    { depthMethod::distance, "distance" },
    { depthMethod::linear, "linear" },
    { depthMethod::interpolated, "interpolated" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::word Foam::CapillaryForce<CloudType>::gradAlphaName() const
{
    return IOobject::groupName("capillaryForce:grad", alphaName_);
}


template<class CloudType>
Foam::word Foam::CapillaryForce<CloudType>::depthFieldName() const
{
    return IOobject::groupName("capillaryForce:depth", alphaName_);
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

    // The VoF's own surface tension
    autoPtr<IOdictionary> tpRead;
    const IOdictionary* tpPtr =
        sprayGranule::transportPropertiesDict(this->mesh(), tpRead);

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
    depth_
    (
        sprayGranule::readEnumOrDefault
        (
            depthMethodNames,
            this->coeffs(),
            "depth",
            depthMethod::distance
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
    coupled_(sprayGranule::readBoolOrDefault(this->coeffs(), "coupled", true)),
    tetFieldPtr_(nullptr),
    tetFieldPointPtr_(nullptr),
    alphaInterpPtr_(nullptr),
    gradAlphaInterpPtr_(nullptr)
{
    // Used only by depth interpolated, but a misspelt scheme must not pass
    // unnoticed until someone switches to it
    if
    (
        !interpolation<scalar>::dictionaryConstructorTablePtr_->found
        (
            interpolationScheme_
        )
    )
    {
        FatalIOErrorInFunction(this->coeffs())
            << "Entry 'interpolationScheme' = " << interpolationScheme_
            << " in dictionary " << this->coeffs().name() << " is not one of "
            << interpolation<scalar>::dictionaryConstructorTablePtr_
               ->sortedToc()
            << exit(FatalIOError);
    }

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
        << " N/m, depth " << depthMethodNames[depth_]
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
    depth_(cf.depth_),
    interpolationScheme_(cf.interpolationScheme_),
    coupled_(cf.coupled_),
    tetFieldPtr_(nullptr),
    tetFieldPointPtr_(nullptr),
    alphaInterpPtr_(nullptr),
    gradAlphaInterpPtr_(nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CapillaryForce<CloudType>::cacheFields(const bool store)
{
    addProfiling(capillary, "sprayGranule::capillaryForce::cacheFields");
    const fvMesh& mesh = this->mesh();
    const word gName(gradAlphaName());

    if (store)
    {
        const volScalarField& alpha = this->alpha();

        if (depth_ != depthMethod::interpolated)
        {
            tetFieldPtr_ =
            (
                depth_ == depthMethod::distance
              ? &updateDepthField(alpha)
              : &alpha
            );

            // The point values cellPoint interpolates between; alpha
            // changes every time step, so rebuild them every time
            tetFieldPointPtr_.reset
            (
                volPointInterpolation::New(mesh).interpolate
                (
                    *tetFieldPtr_
                ).ptr()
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
        tetFieldPtr_ = nullptr;
        tetFieldPointPtr_.clear();
        alphaInterpPtr_.clear();
        gradAlphaInterpPtr_.clear();

        volVectorField* gradPtr =
            mesh.template getObjectPtr<volVectorField>(gName);
        if (gradPtr)
        {
            gradPtr->checkOut();
        }
        // The distance field is kept (it is rebuilt in place): a solver or
        // function object may write or read it between time steps
    }
}


template<class CloudType>
const Foam::volScalarField&
Foam::CapillaryForce<CloudType>::updateDepthField(const volScalarField& alpha)
{
    // Enough layers that every tet a cut particle can sit in has only set
    // cells around its points: the particle radius in cells, plus 2
    const scalar dxMin = Foam::cbrt(gMin(this->mesh().V()));
    const label nLayers = min
    (
        label(20),
        2 + label(std::ceil(0.5*this->owner().Dmax()/dxMin))
    );

    return sprayGranule::surfaceDistance(alpha, nLayers, depthFieldName());
}


template<class CloudType>
void Foam::CapillaryForce<CloudType>::tetValue
(
    const typename CloudType::parcelType& p,
    scalar& value,
    vector& gradient
) const
{
    // cellPoint's linear field in the tet (cell centre a, face points
    // b, c, d) and its gradient: (b-a, c-a, d-a) grad = (fb-fa, fc-fa, fd-fa)
    const fvMesh& mesh = this->mesh();
    const barycentric& w = p.coordinates();
    const tetIndices tetIs = p.currentTetIndices();
    const triFace tri(tetIs.faceTriIs(mesh));
    const pointScalarField& pointValues = tetFieldPointPtr_();

    const scalar fa = (*tetFieldPtr_)[tetIs.cell()];
    const scalar fb = pointValues[tri[0]];
    const scalar fc = pointValues[tri[1]];
    const scalar fd = pointValues[tri[2]];

    value = fa*w[0] + fb*w[1] + fc*w[2] + fd*w[3];

    const tetPointRef tet(tetIs.tet(mesh));
    const tensor edges(tet.b() - tet.a(), tet.c() - tet.a(), tet.d() - tet.a());

    // A flat (degenerate) tet has no gradient: no force rather than noise
    const scalar scale = magSqr(tet.b() - tet.a());
    if (mag(det(edges)) > 1e-9*scale*Foam::sqrt(scale))
    {
        gradient = inv(edges) & vector(fb - fa, fc - fa, fd - fa);
    }
    else
    {
        gradient = Zero;
    }
}


template<class CloudType>
Foam::scalar Foam::CapillaryForce<CloudType>::depth
(
    const typename CloudType::parcelType& p,
    vector& nHat
) const
{
    scalar value = 0;
    vector gradient = Zero;

    if (depth_ == depthMethod::interpolated)
    {
        value = alphaInterpPtr_().interpolate
        (
            p.coordinates(),
            p.currentTetIndices()
        );
        gradient = gradAlphaInterpPtr_().interpolate
        (
            p.coordinates(),
            p.currentTetIndices()
        );
    }
    else
    {
        tetValue(p, value, gradient);
    }

    const scalar magGradient = mag(gradient);
    nHat = (magGradient > VSMALL ? gradient/magGradient : Zero);

    if (depth_ == depthMethod::distance)
    {
        return contactLaws::distanceDepth(value, magGradient);
    }

    return contactLaws::capillaryDepth(value, magGradient);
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
    return coupled_ ? force(p) : forceSuSp(Zero);
}


template<class CloudType>
Foam::forceSuSp Foam::CapillaryForce<CloudType>::calcNonCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    return coupled_ ? forceSuSp(Zero) : force(p);
}


template<class CloudType>
Foam::forceSuSp Foam::CapillaryForce<CloudType>::force
(
    const typename CloudType::parcelType& p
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
