/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "stabilityChecks.H"
#include "checkedRead.H"
#include "pointBins.H"
#include "mathematicalConstants.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stabilityChecks::stabilityChecks
(
    const Time& runTime,
    const sprayGranuleCloud* cloudPtr
)
:
    runTime_(runTime),
    maxOverlap_(0.2),
    maxParticleSpeed_(100),
    alphaTolerance_(1e-6),
    collisionModel_("none")
{
    const dictionary dict
    (
        runTime.controlDict().subOrEmptyDict("stabilityChecks")
    );
    maxOverlap_ = sprayGranule::readScalarInRangeOrDefault
    (
        dict, "maxOverlap", 0.2, 0, false, 1, true, "0 < maxOverlap <= 1"
    );
    maxParticleSpeed_ = sprayGranule::readScalarInRangeOrDefault
    (
        dict, "maxParticleSpeed", 100, 0, false, GREAT, true,
        "maxParticleSpeed > 0 [m/s]"
    );
    // > 0: alpha's round-off alone passes 1 by ~1e-15
    alphaTolerance_ = sprayGranule::readScalarInRangeOrDefault
    (
        dict, "alphaTolerance", 1e-6, 0, false, 1, true,
        "0 < alphaTolerance <= 1"
    );

    if (!cloudPtr || !cloudPtr->solution().active())
    {
        return;
    }

    // The law's coefficients: the engine's dictionary or the stock path's
    // pair model's (both checked by their models already)
    const dictionary& sm =
        cloudPtr->particleProperties().subDict("subModels");
    collisionModel_ = sm.getOrDefault<word>("collisionModel", "none");
    const dictionary* cdPtr = sm.findDict(collisionModel_ + "Coeffs");
    if (cdPtr && !cdPtr->found("E"))
    {
        cdPtr = cdPtr->findDict
        (
            cdPtr->getOrDefault<word>("pairModel", "none") + "Coeffs"
        );
    }
    if (cdPtr && cdPtr->found("E"))
    {
        law_.reset(new contactLawCoeffs(*cdPtr));
        lawDictName_ = cdPtr->name();
    }
    else
    {
        lawDictName_ = collisionModel_ + "Coeffs";
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::string Foam::stabilityChecks::where() const
{
    return
        " (controlDict stabilityChecks, " + runTime_.controlDict().name()
      + ") at time " + runTime_.timeName();
}


void Foam::stabilityChecks::checkCloud
(
    const sprayGranuleCloud& cloud,
    const scalar sigma,
    const scalar alphaMin,
    const scalar alphaMax
) const
{
    // Particle state: finite, and no faster than maxParticleSpeed
    DynamicList<point> xs(cloud.size());
    DynamicList<scalar> rs(cloud.size());
    label nBad = 0;
    scalar vMax = 0;
    for (const auto& p : cloud)
    {
        const point x(p.position());
        const bool finite =
            std::isfinite(magSqr(x)) && std::isfinite(magSqr(p.U()))
         && std::isfinite(magSqr(p.omega())) && std::isfinite(p.d());
        if (!finite)
        {
            ++nBad;
            continue;
        }
        vMax = max(vMax, mag(p.U()));
        xs.append(x);
        rs.append(0.5*p.d());
    }
    reduce(nBad, sumOp<label>());
    reduce(vMax, maxOp<scalar>());

    const scalar Elaw = law_.valid() ? law_->E() : 0;
    const scalar nuLaw = law_.valid() ? law_->nu() : 0;
    const scalar omegaLaw =
        law_.valid() ? max(law_->omegaWet(), law_->omegaDry()) : 0;

    if (nBad)
    {
        FatalErrorInFunction
            << nBad << " parcels have a position, velocity, angular"
            << " velocity or diameter that is not finite" << where()
            << ": the DEM integration diverged; the sub-step is"
            << " collisionResolutionSteps per Hertz contact time with E = "
            << Elaw << " Pa (" << lawDictName_ << ")" << exit(FatalError);
    }
    if (vMax > maxParticleSpeed_)
    {
        FatalErrorInFunction
            << "A parcel moves at " << vMax << " m/s > maxParticleSpeed = "
            << maxParticleSpeed_ << " m/s" << where()
            << ": the DEM integration diverged (E = " << Elaw
            << " Pa, collisionResolutionSteps in " << lawDictName_
            << ") or a force is out of scale (sigma in"
            << " transportProperties, omegaWet/omegaDry = " << omegaLaw
            << " N/m^2)" << exit(FatalError);
    }

    // Largest overlap h/min(r_i, r_j)
    scalar hMax = 0;
    scalar rBarAtMax = 0;
    scalar rMinAtMax = 0;
    if (collisionModel_ != "none" && xs.size() > 1)
    {
        const scalar rMax = max(rs);
        pointBins bins(pointBins::covering(boundBox(xs, false), 2*rMax, xs.size()));
        bins.build(xs);
        bins.forAllPairsWithin
        (
            xs,
            [&](const label n, const label m) { return rs[n] + rs[m]; },
            [&](const label n, const label m)
            {
                const scalar h = rs[n] + rs[m] - mag(xs[n] - xs[m]);
                const scalar rel = h/min(rs[n], rs[m]);
                if (rel > hMax)
                {
                    hMax = rel;
                    rBarAtMax = rs[n]*rs[m]/(rs[n] + rs[m]);
                    rMinAtMax = min(rs[n], rs[m]);
                }
            }
        );
    }
    reduce(hMax, maxOp<scalar>());
    reduce(rBarAtMax, maxOp<scalar>());
    reduce(rMinAtMax, maxOp<scalar>());
    if (hMax > maxOverlap_)
    {
        // What the coefficients predict: the cohesive equilibrium of
        // eqs. 7 and 9, (2/3) Ebar sqrt(rBar h) = 2 pi rBar omega, gives
        // h_eq = 9 pi^2 rBar omega^2/Ebar^2
        const scalar Ebar = (Elaw > 0 ? Elaw/(1 - sqr(nuLaw)) : scalar(0));
        const scalar hEq =
        (
            Ebar > 0
          ? 9*sqr(constant::mathematical::pi)*rBarAtMax*sqr(omegaLaw)
           /sqr(Ebar)
          : GREAT
        );
        // and one capillary load 2 pi r sigma on a Hertz contact,
        // h = (3F/(2 Ebar sqrt(rBar)))^(2/3); loads add up along the force
        // chains from the surface inwards
        const scalar Fcap = constant::mathematical::twoPi*rMinAtMax*sigma;
        const scalar hCap =
        (
            Ebar > 0
          ? Foam::pow(3*Fcap/(2*Ebar*Foam::sqrt(rBarAtMax)), 2.0/3.0)
          : GREAT
        );
        FatalErrorInFunction
            << "Overlap h/r = " << hMax << " > maxOverlap = " << maxOverlap_
            << where() << ": the contacts are too soft for their loads"
            << " (E = " << Elaw << " Pa, omegaWet/omegaDry up to "
            << omegaLaw << " N/m^2 in " << lawDictName_ << "; their cohesive"
            << " equilibrium alone is h_eq = 9 pi^2 rBar omega^2/Ebar^2 = "
            << hEq/max(rMinAtMax, VSMALL) << " r for this pair's sizes, one"
            << " capillary load 2 pi r sigma (sigma = " << sigma
            << " N/m) h = " << hCap/max(rMinAtMax, VSMALL) << " r, and the"
            << " loads add up through the granule): raise E or lower"
            << " omega or sigma" << exit(FatalError);
    }

    Info<< "Stability: max overlap h/r = " << hMax
        << (collisionModel_ == "none" ? " (collisionModel none: not checked)" : "")
        << ", max parcel speed "
        << vMax << " m/s, alpha in [" << alphaMin << ", "
        << alphaMax << "]" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stabilityChecks::check
(
    const volScalarField& alpha,
    const volVectorField& U,
    const sprayGranuleCloud* cloudPtr,
    const scalar sigma
) const
{
    // The fluid: alpha within its bounds, velocity finite
    const scalar alphaMin = gMin(alpha.primitiveField());
    const scalar alphaMax = gMax(alpha.primitiveField());
    if
    (
        !std::isfinite(alphaMin) || !std::isfinite(alphaMax)
     || alphaMin < -alphaTolerance_ || alphaMax > 1 + alphaTolerance_
    )
    {
        FatalErrorInFunction
            << alpha.name() << " in [" << alphaMin << ", " << alphaMax
            << "] violates alphaTolerance = " << alphaTolerance_ << where()
            << ": the alpha equation lost boundedness; lower maxAlphaCo or"
            << " maxEvaporationCo (controlDict)" << exit(FatalError);
    }
    if (!std::isfinite(gMax(mag(U.primitiveField())())))
    {
        FatalErrorInFunction
            << "The fluid velocity is not finite" << where()
            << ": lower maxCo or maxCapillaryCo (controlDict)"
            << exit(FatalError);
    }

    if (cloudPtr)
    {
        checkCloud(*cloudPtr, sigma, alphaMin, alphaMax);
    }
}


// ************************************************************************* //
