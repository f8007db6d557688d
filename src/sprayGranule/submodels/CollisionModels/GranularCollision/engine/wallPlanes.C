/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "wallPlanes.H"
#include "cpuDispatch.H"
#include "wallPolyPatch.H"
#include "SubField.H"
#include "Pstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::wallPlanes::findPlanes
(
    const polyMesh& mesh,
    const dictionary& dict
)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    // The mesh's bounds are those of the whole domain (reduced): the same
    // tolerance on every processor
    const scalar tol = 1e-9*mesh.bounds().mag();

    // Every distinct (normal, offset) of the wall faces is one plane, so a
    // box with all walls in one patch gives its six planes
    const label maxPlanes = 64;

    DynamicList<word> planePatch;

    auto addPlane = [&](const point& cf, const vector& nf, const word& name)
    {
        forAll(normal_, wi)
        {
            if
            (
                (nf & normal_[wi]) > 1 - 1e-8
             && mag((cf - point_[wi]) & normal_[wi]) < tol
            )
            {
                return false;
            }
        }
        point_.append(cf);
        normal_.append(nf);
        planePatch.append(name);

        if (normal_.size() > maxPlanes)
        {
            FatalIOErrorInFunction(dict)
                << "walls planes: the wall patches have more than "
                << maxPlanes << " distinct planes (patch " << name
                << " is curved?)." << nl
                << "    The engine treats walls as infinite planes of a"
                << " convex domain: use walls none, or pairCollision"
                << " with a wall model." << exit(FatalIOError);
        }
        return true;
    };

    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];

        if (!isA<wallPolyPatch>(pp))
        {
            continue;
        }

        forAll(pp, facei)
        {
            // Boundary normals point out of the domain; the plane's points
            // into it, so that a positive distance is inside
            const vector nf
            (
                -pp.faceAreas()[facei]/mag(pp.faceAreas()[facei])
            );
            addPlane(pp.faceCentres()[facei], nf, pp.name());
        }
    }

    // Planes of all processors in processor order (a processor need not
    // hold a face of every wall)
    if (Pstream::parRun())
    {
        List<List<point>> allPoint(Pstream::nProcs());
        List<List<vector>> allNormal(Pstream::nProcs());
        List<wordList> allPatch(Pstream::nProcs());
        allPoint[Pstream::myProcNo()] = point_;
        allNormal[Pstream::myProcNo()] = normal_;
        allPatch[Pstream::myProcNo()] = planePatch;
        Pstream::gatherList(allPoint);
        Pstream::scatterList(allPoint);
        Pstream::gatherList(allNormal);
        Pstream::scatterList(allNormal);
        Pstream::gatherList(allPatch);
        Pstream::scatterList(allPatch);

        point_.clear();
        normal_.clear();
        planePatch.clear();
        forAll(allPoint, proci)
        {
            forAll(allPoint[proci], k)
            {
                addPlane
                (
                    allPoint[proci][k],
                    allNormal[proci][k],
                    allPatch[proci][k]
                );
            }
        }
    }

    forAll(normal_, wi)
    {
        Info<< "granularCollision: wall plane of patch " << planePatch[wi]
            << " through " << point_[wi] << ", normal "
            << normal_[wi] << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallPlanes::wallPlanes(const polyMesh& mesh, const dictionary& dict)
{
    const word walls(dict.lookupOrDefault<word>("walls", "none"));

    if (walls == "none")
    {
        return;
    }
    if (walls != "planes")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'walls' = " << walls << " in dictionary " << dict.name()
            << " is not known." << nl
            << "    Required: walls none | planes" << exit(FatalIOError);
    }

    coeffsPtr_.reset
    (
        new contactLawCoeffs
        (
            dict.found("wallCoeffs") ? dict.subDict("wallCoeffs") : dict
        )
    );
    stepsPtr_.reset(new subCycleChoice(coeffsPtr_()));

    // Without wallCoeffs the walls share the pairs' dictionary, whose
    // rolling resistance is the pairs'; in wallCoeffs it would be ignored
    if
    (
        dict.found("wallCoeffs")
     && coeffsPtr_().rollingResistance() != rollingLoad::none
    )
    {
        const dictionary& wd = dict.subDict("wallCoeffs");
        FatalIOErrorInFunction(wd)
            << "Entry 'rollingResistance' in dictionary " << wd.name()
            << " is not applied at walls: the rolling resistance acts"
            << " between particles only (set it in " << dict.name() << ")"
            << exit(FatalIOError);
    }

    findPlanes(mesh, dict);
}


Foam::wallPlanes::wallPlanes(const wallPlanes& w)
:
    coeffsPtr_
    (
        w.coeffsPtr_.valid() ? new contactLawCoeffs(w.coeffsPtr_()) : nullptr
    ),
    stepsPtr_
    (
        w.stepsPtr_.valid() ? new subCycleChoice(w.stepsPtr_()) : nullptr
    ),
    point_(w.point_),
    normal_(w.normal_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallPlanes::clearHistories()
{
    candidates_.clear();
    xi_.clear();
    pending_.clear();
}


void Foam::wallPlanes::selectCandidates
(
    const demParticles& p,
    const scalar skin
)
{
    const label nW = size();
    forAll(candidates_, k)
    {
        if (magSqr(xi_[k]) > 0)
        {
            pending_[candidates_[k]] = xi_[k];
        }
    }
    candidates_.clear();
    xi_.clear();
    for (label i = 0; i < p.nOwn; ++i)
    {
        for (label wi = 0; wi < nW; ++wi)
        {
            if (distance(wi, p.x[i]) < p.r[i] + skin)
            {
                const label iw = i*nW + wi;
                candidates_.append(iw);
                const auto it = pending_.find(iw);
                xi_.append(it == pending_.end() ? vector::zero : it->second);
            }
        }
    }
    pending_.clear();
}


SPRAYGRANULE_CPU_DISPATCH
void Foam::wallPlanes::addForces
(
    demParticles& p,
    const scalar dt,
    const bool note,
    scalar& vn2Max,
    UList<symmTensor>& dampingTensor
)
{
    const label nW = size();
    if (!nW)
    {
        return;
    }

    const contactLawCoeffs& wc = coeffsPtr_();

    // The law's coefficients once; the cohesion per contact (its alpha)
    contactLaws::contactParameters par(wc.parameters(0, 0));

    forAll(candidates_, k)
    {
        const label iw = candidates_[k];
        const label i = iw/nW;
        const label wi = iw - i*nW;
        vector& xi = xi_[k];
        const scalar d = distance(wi, p.x[i]);

        if (d >= p.r[i])
        {
            xi = Zero;
            continue;
        }

        const contactLaws::contactGeometry g =
            contactLaws::makeWallContactGeometry
            (
                p.x[i],
                p.x[i] - d*normal_[wi],
                p.r[i],
                p.v[i],
                p.w[i],
                Zero
            );

        par.omega = contactLaws::effectiveCohesion
        (
            p.alpha[i], p.alpha[i], wc.omegaWet(), wc.omegaDry()
        );
        const contactLaws::contactForce cf =
            contactLaws::contactLaw(g, par, dt, xi);
        if (dampingTensor.size())
        {
            dampingTensor[i] +=
                contactLaws::dampingCoefficient(g, par.gamma)*sqr(g.n);
        }

        p.F[i] += cf.total();
        p.T[i] += (-p.r[i]*g.n) ^ cf.Ft;
        vn2Max = max(vn2Max, sqr(g.vRel & g.n));

        if (note)
        {
            stepsPtr_->noteContact(g, 1/p.invM[i]);
        }
    }
}


// ************************************************************************* //
