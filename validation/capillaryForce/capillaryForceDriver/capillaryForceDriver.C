/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    capillaryForceDriver

Description
    Verification driver for the capillary force of eq. 14 (ParticleForce
    'capillary' of libsprayGranule) in a frozen, flat liquid surface: the
    field alpha.water of the start time, liquid below the plane z = z0.
    The cloud is the library's sprayGranuleCloud, built from
    constant/kinematicCloudProperties; no flow is solved (U = 0, uniform
    rho and mu = nu rhoInf from constant/transportProperties, g = 0).

    -mode probe:  holds a particle of diameter D at depths d = z0 - z from
                  -1.2 r to 1.2 r at several lateral positions in a cell and
                  writes the force along the normal into the liquid, as the
                  cloud's force list returns it (OpenFOAM's interpolation of
                  alpha and grad(alpha)), next to eq. 14 at the true depth.
    -mode phases: holds the particle a quarter of the column from its top
                  and from its bottom, in the gas and in the liquid beyond
                  the force's distance band (fine cells), and writes the
                  depth the force sees there: it must keep the phase's sign.
    -mode settle: releases one particle at depth depth0*r and evolves the
                  cloud to endTime (controlDict) writing its depth every
                  step; drag (stokesDrag or sphereDrag among the cloud's
                  particleForces) makes it come to rest.

    Output: a CSV file (-output), one header line.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sprayGranuleCloud.H"
#include "CapillaryForce.H"
#include "capillaryLaw.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

typedef Foam::sprayGranuleCloud::parcelType parcelType;
typedef Foam::sprayGranuleCloud::kinematicCloudType kinematicCloudType;

//- The capillary force of the cloud's force list (FatalError if absent)
const Foam::CapillaryForce<kinematicCloudType>& capillary
(
    const Foam::sprayGranuleCloud& cloud
)
{
    for (const auto& f : cloud.forces())
    {
        const auto* cPtr =
            dynamic_cast<const Foam::CapillaryForce<kinematicCloudType>*>(&f);
        if (cPtr)
        {
            return *cPtr;
        }
    }
    FatalErrorInFunction
        << "No 'capillary' among the particleForces of "
        << cloud.subModelProperties().name() << Foam::exit(Foam::FatalError);
    return *static_cast<const Foam::CapillaryForce<kinematicCloudType>*>
    (
        nullptr
    );
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Capillary force (eq. 14) of a frozen flat interface on one"
        " particle: force against depth (probe) or release and settle"
    );
    argList::noParallel();
    argList::addOption("mode", "probe|phases|settle", "what to do (probe)");
    argList::addOption("z0", "scalar", "height of the surface [m]");
    argList::addOption("diameter", "scalar", "particle diameter [m]");
    argList::addOption("depth0", "scalar", "settle: initial depth/r (-0.8)");
    argList::addOption("output", "file", "CSV output (capillary.csv)");
    argList::addOption
    (
        "offset",
        "vector",
        "settle: lateral start from the domain centre in cells ((0.23 0.11 0))"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word mode(args.getOrDefault<word>("mode", "probe"));
    const scalar z0 = args.get<scalar>("z0");
    const scalar D = args.get<scalar>("diameter");
    const scalar r = 0.5*D;
    const fileName output
    (
        args.getOrDefault<fileName>("output", "capillary.csv")
    );

    // Registered, so that the capillary force takes its sigma from here,
    // as from the VoF mixture in the solver
    IOdictionary transportProperties
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const dimensionedScalar rhoInf("rhoInf", dimDensity, transportProperties);
    const dimensionedScalar nu("nu", dimViscosity, transportProperties);

    volScalarField rho
    (
        IOobject("rho", runTime.timeName(), mesh),
        mesh,
        rhoInf
    );
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );
    volScalarField mu
    (
        IOobject("mu", runTime.timeName(), mesh),
        mesh,
        nu*rhoInf
    );
    const dimensionedVector g("g", dimAcceleration, Zero);

    sprayGranuleCloud cloud("kinematicCloud", rho, U, mu, g);

    const CapillaryForce<kinematicCloudType>& cap = capillary(cloud);
    const scalar theta = cap.theta();
    const scalar sigma = cap.sigma();
    const scalar rhoP =
        cloud.constProps().dict().get<scalar>("rho0");

    // Cell size of the (uniform, cubic-celled) mesh
    const scalar delta = std::cbrt(gAverage(mesh.V()));
    const boundBox& bb = mesh.bounds();
    const point c = bb.centre();

    OFstream os(output);
    os.precision(10);

    // One parcel of the probed size in the cloud, as in a run: the force
    // sizes its distance band by the largest parcel
    auto addSizingParcel = [&]()
    {
        parcelType* pPtr = new parcelType(mesh, c, mesh.findCell(c));
        pPtr->d() = D;
        pPtr->rho() = rhoP;
        pPtr->nParticle() = 1;
        cloud.addParticle(pPtr);
    };

    if (mode == "probe")
    {
        // Lateral positions in units of the cell size, from the column
        // through the domain centre: the interpolation is per tet, so the
        // force depends on where in the cell the particle sits
        const List<Vector2D<scalar>> lateral
        ({
            {0, 0}, {0.23, 0.11}, {-0.31, 0.37}, {0.44, -0.46}, {0.12, -0.21}
        });
        const label nDepth = 241;
        const scalar dt = runTime.deltaTValue();

        addSizingParcel();

        cloud.forces().cacheFields(true);
        parcelType::trackingData td(cloud);

        os  << "lateral,d_over_r,F_num,F_exact,F_lateral,dEst_over_r" << nl;
        forAll(lateral, k)
        {
            for (label i = 0; i < nDepth; ++i)
            {
                const scalar d = (-1.2 + 2.4*i/(nDepth - 1))*r;
                const point pos
                (
                    c.x() + lateral[k].x()*delta,
                    c.y() + lateral[k].y()*delta,
                    z0 - d
                );
                const label celli = mesh.findCell(pos);
                if (celli < 0)
                {
                    FatalErrorInFunction
                        << "Probe point " << pos << " is outside the mesh"
                        << exit(FatalError);
                }
                parcelType p(mesh, pos, celli);
                p.d() = D;
                p.rho() = rhoP;
                p.nParticle() = 1;

                const forceSuSp F = cloud.forces().calcCoupled
                (
                    p, td, dt, p.mass(), 0, mu[celli]
                );
                // The liquid is below: the normal into it is -z
                const vector& Su = F.Su();
                // The depth the force sees, for the report
                vector nHat;
                const scalar dEst = cap.depth(p, nHat);
                os  << k << ',' << d/r << ',' << -Su.z() << ','
                    << contactLaws::capillaryForceMag(r, sigma, theta, d)
                    << ',' << Foam::sqrt(sqr(Su.x()) + sqr(Su.y()))
                    << ',' << max(min(dEst/r, 100), -100) << nl;
            }
        }
        cloud.forces().cacheFields(false);
    }
    else if (mode == "phases")
    {
        addSizingParcel();
        parcelType::trackingData td(cloud);
        cloud.forces().cacheFields(true);
        os  << "side,d_over_r,dEst_over_r,F_normal" << nl;
        // A quarter of the column from the top and from the bottom: in from
        // the end walls, whose patch values tilt the point values there
        const scalar h = bb.max().z() - bb.min().z();
        const List<Tuple2<word, scalar>> sides
        ({
            {"gas", bb.max().z() - 0.25*h}, {"liquid", bb.min().z() + 0.25*h}
        });
        for (const Tuple2<word, scalar>& side : sides)
        {
            const point pos(c.x() + 0.23*delta, c.y() + 0.11*delta, side.second());
            parcelType p(mesh, pos, mesh.findCell(pos));
            p.d() = D;
            p.rho() = rhoP;
            p.nParticle() = 1;
            const label celli = p.cell();
            const forceSuSp F = cloud.forces().calcCoupled
            (
                p, td, runTime.deltaTValue(), p.mass(), 0, mu[celli]
            );
            vector nHat;
            const scalar dEst = cap.depth(p, nHat);
            os  << side.first() << ',' << (z0 - pos.z())/r << ','
                << max(min(dEst/r, 100), -100) << ',' << -F.Su().z() << nl;
        }
        cloud.forces().cacheFields(false);
    }
    else if (mode == "settle")
    {
        const scalar depth0 = args.getOrDefault<scalar>("depth0", -0.8);
        // Off the cell edges through the domain centre: a generic tet
        const vector offset
        (
            args.getOrDefault<vector>("offset", vector(0.23, 0.11, 0))
        );
        const point c0(c.x() + offset.x()*delta, c.y() + offset.y()*delta, 0);
        const point pos0(c0.x(), c0.y(), z0 - depth0*r);

        parcelType* pPtr = new parcelType(mesh, pos0, mesh.findCell(pos0));
        pPtr->d() = D;
        pPtr->rho() = rhoP;
        pPtr->nParticle() = 1;
        pPtr->typeId() = 0;
        cloud.addParticle(pPtr);

        Info<< "Settling: r = " << r << " m, theta = " << radToDeg(theta)
            << " deg, sigma = " << sigma << " N/m, expected depth "
            << contactLaws::capillaryEquilibriumDepth(r, theta)/r << " r"
            << nl << endl;

        os  << "t,depth_over_r,lateral_over_r,U_z" << nl;
        os  << 0 << ',' << depth0 << ',' << 0 << ',' << 0 << nl;

        while (runTime.loop())
        {
            cloud.evolve();

            if (cloud.size() != 1)
            {
                FatalErrorInFunction
                    << "The particle left the domain at t = "
                    << runTime.timeName() << exit(FatalError);
            }
            const parcelType& p = *cloud.begin();
            const point x = p.position();
            os  << runTime.value() << ',' << (z0 - x.z())/r << ','
                << Foam::sqrt(sqr(x.x() - c0.x()) + sqr(x.y() - c0.y()))/r
                << ',' << p.U().z() << nl;
        }
    }
    else
    {
        FatalErrorInFunction
            << "Unknown -mode " << mode << "; use probe, phases or settle"
            << exit(FatalError);
    }

    Info<< "Wrote " << output << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
