// Stop before a run turns into garbage (validation/stability): at the end of
// every step, before it is written, the particle state and the liquid
// fraction are checked against the limits of the optional controlDict
// dictionary 'stabilityChecks' (defaults below); a violation ends the run
// with a FatalError naming the limit, the value found and the parameters
// that set it. The last written time stays the last good state.
//
//     stabilityChecks
//     {
//         maxOverlap          0.2;    // largest overlap h/r_min of a pair
//         maxParticleSpeed    100;    // [m/s]
//         alphaTolerance      1e-6;   // alpha within [-tol, 1 + tol], tol > 0
//     }
//
// Why these limits: Hertz's law (eq. 7) and the intersection-area cohesion
// (eq. 9) hold for h << r, and at h = 0.2 r a particle overlaps the
// neighbours of its neighbours, so pairs no longer add up; the capillary
// well gives a released particle at most sqrt(2 pi r^2 sigma (1 + |cos
// Theta|)^2/m) (1-5 m/s in the stability suite), so 100 m/s is a
// diverged integration, not physics; alpha's bound is the one MULES with
// the evaporation source keeps (validation/d2Law: |error| < 1e-13).
// Pairs are searched on each rank: a pair across a processor boundary is
// not checked.
{
    const dictionary stabDict
    (
        runTime.controlDict().subOrEmptyDict("stabilityChecks")
    );
    // An optional limit, checked like every keyword the project reads: a
    // bad value is a FatalIOError naming keyword and file
    auto limit = [&stabDict]
    (
        const word& key, const scalar deflt, const scalar lo,
        const bool loInclusive, const scalar hi, const char* rule
    )
    {
        const scalar v = stabDict.getOrDefault<scalar>(key, deflt);
        if (!std::isfinite(v) || (loInclusive ? v < lo : v <= lo) || v > hi)
        {
            FatalIOErrorInFunction(stabDict)
                << "Entry '" << key << "' = " << v << " in dictionary "
                << stabDict.name() << " is out of range." << nl
                << "    Required: " << rule << nl << exit(FatalIOError);
        }
        return v;
    };
    const scalar maxOverlap =
        limit("maxOverlap", 0.2, 0, false, 1, "0 < maxOverlap <= 1");
    const scalar maxParticleSpeed = limit
    (
        "maxParticleSpeed", 100, 0, false, GREAT, "maxParticleSpeed > 0 [m/s]"
    );
    const scalar alphaTolerance = limit
    (
        // > 0: alpha's round-off alone passes 1 by ~1e-15
        "alphaTolerance", 1e-6, 0, false, 1, "0 < alphaTolerance <= 1"
    );
    const word where
    (
        " (controlDict stabilityChecks, " + runTime.controlDict().name()
      + ") at time " + runTime.timeName()
    );

    // The fluid: alpha within its bounds, velocity finite
    const scalar alphaMinNow = gMin(alpha1.primitiveField());
    const scalar alphaMaxNow = gMax(alpha1.primitiveField());
    if
    (
        !std::isfinite(alphaMinNow) || !std::isfinite(alphaMaxNow)
     || alphaMinNow < -alphaTolerance || alphaMaxNow > 1 + alphaTolerance
    )
    {
        FatalErrorInFunction
            << "alpha.water in [" << alphaMinNow << ", " << alphaMaxNow
            << "] violates alphaTolerance = " << alphaTolerance << where
            << ": the alpha equation lost boundedness; lower maxAlphaCo or"
            << " maxEvaporationCo (controlDict)" << exit(FatalError);
    }
    const scalar magUMaxNow = gMax(mag(U.primitiveField())());
    if (!std::isfinite(magUMaxNow))
    {
        FatalErrorInFunction
            << "The fluid velocity is not finite" << where
            << ": lower maxCo or maxCapillaryCo (controlDict)"
            << exit(FatalError);
    }

    if (cloudPtr.valid())
    {
        const sprayGranuleCloud& cloud = cloudPtr();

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

        // The contact law's coefficients, only to name them in a message:
        // the engine's dictionary or the stock path's pair model's
        const dictionary& sm = cloud.particleProperties().subDict("subModels");
        const word cm(sm.getOrDefault<word>("collisionModel", "none"));
        const dictionary* cdPtr = sm.findDict(cm + "Coeffs");
        if (cdPtr && !cdPtr->found("E"))
        {
            cdPtr = cdPtr->findDict
            (
                cdPtr->getOrDefault<word>("pairModel", "none") + "Coeffs"
            );
        }
        const dictionary cd(cdPtr ? *cdPtr : dictionary::null);
        const scalar Elaw = cd.getOrDefault<scalar>("E", 0);
        const scalar nuLaw = cd.getOrDefault<scalar>("nu", 0);
        const scalar omegaLaw = max
        (
            cd.getOrDefault<scalar>("omegaWet", 0),
            cd.getOrDefault<scalar>("omegaDry", 0)
        );
        const word lawName(cdPtr ? cdPtr->name() : fileName(cm + "Coeffs"));

        if (nBad)
        {
            FatalErrorInFunction
                << nBad << " parcels have a position, velocity, angular"
                << " velocity or diameter that is not finite" << where
                << ": the DEM integration diverged; the sub-step is"
                << " collisionResolutionSteps per Hertz contact time with E = "
                << Elaw << " Pa (" << lawName << ")" << exit(FatalError);
        }
        if (vMax > maxParticleSpeed)
        {
            FatalErrorInFunction
                << "A parcel moves at " << vMax << " m/s > maxParticleSpeed = "
                << maxParticleSpeed << " m/s" << where
                << ": the DEM integration diverged (E = " << Elaw
                << " Pa, collisionResolutionSteps in " << lawName
                << ") or a force is out of scale (sigma in"
                << " transportProperties, omegaWet/omegaDry = " << omegaLaw
                << " N/m^2)" << exit(FatalError);
        }

        // Largest overlap h/min(r_i, r_j), pairs from a cell list of
        // cells 2 r_max wide (every touching pair in 27 cells). Without a
        // collision model particles pass through each other by design:
        // their overlaps say nothing about the contacts
        scalar hMax = 0;
        scalar rBarAtMax = 0;
        scalar rMinAtMax = 0;
        if (cm != "none" && xs.size() > 1)
        {
            const scalar rMax = max(rs);
            const scalar w = 2*rMax;
            const boundBox bb(xs, false);
            const label nx = label(bb.span().x()/w) + 1;
            const label ny = label(bb.span().y()/w) + 1;
            const label nz = label(bb.span().z()/w) + 1;
            auto cellOf = [&](const point& x, label& i, label& j, label& k)
            {
                i = min(label((x.x() - bb.min().x())/w), nx - 1);
                j = min(label((x.y() - bb.min().y())/w), ny - 1);
                k = min(label((x.z() - bb.min().z())/w), nz - 1);
            };
            // Linked lists: sparse drops in a large box stay O(N) in memory
            // through a hash of the occupied cells
            Map<label> head(2*xs.size());
            labelList next(xs.size(), -1);
            forAll(xs, n)
            {
                label i, j, k;
                cellOf(xs[n], i, j, k);
                const label key = i + nx*(j + ny*k);
                auto iter = head.find(key);
                if (iter.found())
                {
                    next[n] = iter.val();
                    iter.val() = n;
                }
                else
                {
                    head.insert(key, n);
                }
            }
            forAll(xs, n)
            {
                label i, j, k;
                cellOf(xs[n], i, j, k);
                for (label kk = max(k - 1, 0); kk <= min(k + 1, nz - 1); ++kk)
                for (label jj = max(j - 1, 0); jj <= min(j + 1, ny - 1); ++jj)
                for (label ii = max(i - 1, 0); ii <= min(i + 1, nx - 1); ++ii)
                {
                    const auto iter = head.cfind(ii + nx*(jj + ny*kk));
                    if (!iter.found())
                    {
                        continue;
                    }
                    for (label m = iter.val(); m >= 0; m = next[m])
                    {
                        if (m <= n)
                        {
                            continue;
                        }
                        const scalar h =
                            rs[n] + rs[m] - mag(xs[n] - xs[m]);
                        const scalar rel = h/min(rs[n], rs[m]);
                        if (rel > hMax)
                        {
                            hMax = rel;
                            rBarAtMax = rs[n]*rs[m]/(rs[n] + rs[m]);
                            rMinAtMax = min(rs[n], rs[m]);
                        }
                    }
                }
            }
        }
        reduce(hMax, maxOp<scalar>());
        reduce(rBarAtMax, maxOp<scalar>());
        reduce(rMinAtMax, maxOp<scalar>());
        if (hMax > maxOverlap)
        {
            // What the coefficients predict: the cohesive equilibrium of
            // eqs. 7 and 9, (2/3) Ebar sqrt(rBar h) = 2 pi rBar omega, gives
            // h_eq = 9 pi^2 rBar omega^2/Ebar^2
            const scalar Ebar =
                (Elaw > 0 ? Elaw/(1 - sqr(nuLaw)) : scalar(0));
            const scalar hEq =
            (
                Ebar > 0
              ? 9*sqr(constant::mathematical::pi)*rBarAtMax*sqr(omegaLaw)
               /sqr(Ebar)
              : GREAT
            );
            // and one capillary load 2 pi r sigma on a Hertz contact,
            // h = (3F/(2 Ebar sqrt(rBar)))^(2/3); loads add up along the
            // force chains from the surface inwards
            const scalar Fcap =
                constant::mathematical::twoPi*rMinAtMax*sigmaConst.value();
            const scalar hCap =
            (
                Ebar > 0
              ? Foam::pow(3*Fcap/(2*Ebar*Foam::sqrt(rBarAtMax)), 2.0/3.0)
              : GREAT
            );
            FatalErrorInFunction
                << "Overlap h/r = " << hMax << " > maxOverlap = " << maxOverlap
                << where << ": the contacts are too soft for their loads"
                << " (E = " << Elaw << " Pa, omegaWet/omegaDry up to "
                << omegaLaw << " N/m^2 in " << lawName << "; their cohesive"
                << " equilibrium alone is h_eq = 9 pi^2 rBar omega^2/Ebar^2 = "
                << hEq/max(rMinAtMax, VSMALL) << " r for this pair's sizes, one"
                << " capillary load 2 pi r sigma (sigma = " << sigmaConst.value()
                << " N/m) h = " << hCap/max(rMinAtMax, VSMALL) << " r, and the"
                << " loads add up through the granule): raise E or lower"
                << " omega or sigma" << exit(FatalError);
        }

        Info<< "Stability: max overlap h/r = " << hMax
            << (cm == "none" ? " (collisionModel none: not checked)" : "")
            << ", max parcel speed "
            << vMax << " m/s, alpha in [" << alphaMinNow << ", "
            << alphaMaxNow << "]" << endl;
    }
}
