/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "cloudCoupling.H"
#include "profiling.H"
#include "massWeightedSpread.H"
#include "torqueCouple.H"
#include "checkedRead.H"
#include "GranularCollision.H"
#include "LiquidFrameDragForce.H"
#include "liquidBody.H"
#include "transportPropertiesDict.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Keywords that moved into the coupling sub-dictionary: an old case must
//  not run with silent defaults
void refuseMoved
(
    const dictionary& dict,
    const word& keyword,
    const word& now
)
{
    if (dict.found(keyword, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in " << dict.name()
            << " is no longer read: write '" << now << "' in the 'coupling'"
            << " sub-dictionary of the cloud's properties" << nl
            << "    coupling { deposition massWeighted; forceIn faces;"
            << " torque none; drag conservative; }"
            << exit(FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudCoupling::cloudCoupling
(
    const volVectorField& U,
    const volScalarField& rho,
    const sprayGranuleCloud* cloudPtr
)
:
    rho_(rho),
    rhoL_(0),
    coeffs_
    (
        cloudPtr ? cloudPtr->particleProperties() : dictionary::null
    ),
    force_
    (
        IOobject
        (
            "cloudForce",
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            cloudPtr ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        U.mesh(),
        dimensionedVector(dimForce/dimVolume, Zero),
        extrapolatedCalculatedFvPatchVectorField::typeName
    ),
    SU_(new fvVectorMatrix(U, dimForce))
{
    const dictionary& controlDict = U.time().controlDict();
    refuseMoved(controlDict, "cloudCoupling", "deposition");
    refuseMoved(controlDict, "cloudForceIn", "forceIn");
    refuseMoved(controlDict, "cloudCouplingTorque", "torque");

    if (!cloudPtr)
    {
        return;
    }

    if (coeffs_.rigidLiquid)
    {
        autoPtr<IOdictionary> tpRead;
        rhoL_ = sprayGranule::phaseDensity
        (
            sprayGranule::phaseDict
            (
                U.mesh(), coeffs_.alphaName,
                cloudPtr->particleProperties().subOrEmptyDict("coupling"),
                tpRead
            )
        );
    }

    Info<< "Cloud coupling (eq. 11): deposition "
        << (
               coeffs_.none ? "none (held by the drop's frame)"
             : coeffs_.liquidBody ? "liquidBody"
             : coeffs_.rigidLiquid ? "rigidLiquid"
             : coeffs_.massWeighted ? "massWeighted" : "cell"
           )
        << ", force in "
        << (coeffs_.forceInFaces ? "faces" : "cells") << ", torque "
        << (coeffs_.torque ? "cells" : "none") << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cloudCoupling::depositRigid
(
    sprayGranuleCloud& cloud,
    const volVectorField& U
)
{
    const fvMesh& mesh = U.mesh();
    const scalar dt = mesh.time().deltaTValue();
    const volScalarField& alpha =
        mesh.lookupObject<volScalarField>(coeffs_.alphaName);

    // The liquid as the drag in its frame saw it at the start of the step
    // (the same numbers), else from the fields (alpha and U are those of
    // the start: the cloud evolves first)
    liquidBody body;
    const LiquidFrameDragForce<sprayGranuleCloud::kinematicCloudType>*
        dragPtr = nullptr;
    forAll(cloud.forces(), fi)
    {
        const auto* ptr = dynamic_cast
        <
            const LiquidFrameDragForce<sprayGranuleCloud::kinematicCloudType>*
        >(&cloud.forces()[fi]);
        if (ptr)
        {
            dragPtr = ptr;
        }
    }
    body = dragPtr ? dragPtr->body() : liquidBody(alpha, rhoL_, U);

    // The reactions' total force and their torque about the centroid, from
    // each cell's reaction and its moment about the cell's centre (the
    // engine's <cloud>:UTransMoment)
    const auto* momentPtr =
        mesh.findObject<volVectorField::Internal>
        (
            cloud.name() + ":UTransMoment"
        );
    if (!momentPtr && cloud.solution().coupled())
    {
        FatalIOErrorInFunction(cloud.particleProperties())
            << "Entry 'deposition rigidLiquid' (coupling) in "
            << cloud.particleProperties().name() << " needs the moments of"
            << " the coupled impulses, which only the collision model"
            << " granularCollision records: use it, or another deposition"
            << exit(FatalIOError);
    }
    const vectorField& UTrans = cloud.UTrans().field();
    const vector F(gSum(UTrans)/dt);
    vector T(gSum((mesh.C().primitiveField() - body.centroid()) ^ UTrans));
    if (momentPtr)
    {
        T += gSum(momentPtr->field());
    }
    T /= dt;

    force_.primitiveFieldRef() = body.forceDensity(alpha, rhoL_, F, T);
    force_.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cloudCoupling::correct
(
    sprayGranuleCloud& cloud,
    volVectorField& U
)
{
    addProfiling(coupling, "sprayGranule::cloudCoupling::correct");
    const fvMesh& mesh = U.mesh();
    const scalar dt = mesh.time().deltaTValue();

    // The semi-implicit drag's two parts, and the particles' impulse
    // UTrans/(V dt) as the force density
    SU_ = cloud.SU(U);
    force_.primitiveFieldRef() = cloud.UTrans().field()/(mesh.V().field()*dt);
    force_.correctBoundaryConditions();
    SU_.ref().source() += cloud.UTrans().field()/dt;

    if (coeffs_.none)
    {
        // The drop's frame holds the reactions: what it took, for the
        // momentum's bookkeeping
        const vector F(gSum(cloud.UTrans().field())/dt);
        Info<< "Cloud coupling: the frame held the reactions' force " << F
            << " N" << endl;
        SU_ = tmp<fvVectorMatrix>(new fvVectorMatrix(U, dimForce));
        force_.primitiveFieldRef() = Zero;
        force_.correctBoundaryConditions();
        return;
    }
    if (coeffs_.liquidBody)
    {
        // The reactions went to the DEM's liquid body (liquidFrameDrag);
        // the resolved liquid is not driven. Without that body they would
        // be lost
        bool body = false;
        forAll(cloud.forces(), fi)
        {
            const auto* ptr = dynamic_cast
            <
                const LiquidFrameDragForce
                <
                    sprayGranuleCloud::kinematicCloudType
                >*
            >(&cloud.forces()[fi]);
            body = body || (ptr && ptr->frameBody());
        }
        if (!body && cloud.solution().coupled())
        {
            FatalIOErrorInFunction(cloud.particleProperties())
                << "Entry 'deposition liquidBody' (coupling) in "
                << cloud.particleProperties().name() << " needs the"
                << " particle force liquidFrameDrag with 'frame body', whose"
                << " liquid body takes the reactions" << exit(FatalIOError);
        }
        SU_ = tmp<fvVectorMatrix>(new fvVectorMatrix(U, dimForce));
        force_.primitiveFieldRef() = Zero;
        force_.correctBoundaryConditions();
        return;
    }
    if (coeffs_.rigidLiquid)
    {
        depositRigid(cloud, U);
    }

    // The moment the reactions have about their cells' centres (the
    // engine's <cloud>:UTransMoment), which the cell average and the
    // spreading below would lose: a couple over each cell's neighbourhood
    // restores it
    tmp<volVectorField> tCouple;
    if (coeffs_.torque)
    {
        const auto* momentPtr =
            mesh.findObject<volVectorField::Internal>
            (
                cloud.name() + ":UTransMoment"
            );
        if (momentPtr)
        {
            tCouple = sprayGranule::torqueCouple
            (
                force_, momentPtr->field()/dt, rho_, coeffs_.massWeighted
            );
        }
        else if (cloud.solution().coupled())
        {
            // Only the engine records the moments
            FatalIOErrorInFunction(cloud.particleProperties())
                << "Entry 'torque cells' (coupling) in "
                << cloud.particleProperties().name() << " needs the moments"
                << " of the coupled impulses, which only the collision model"
                << " granularCollision records: use it, or 'torque none'"
                << exit(FatalIOError);
        }
    }

    // Eq. 11 puts the reaction in the particle's own cell; massWeighted
    // spreads it by mass over the cell and its face neighbours (total kept)
    if (coeffs_.massWeighted)
    {
        force_ = sprayGranule::massWeightedSpread(force_, rho_);
    }
    if (tCouple.valid())
    {
        force_ += tCouple();
    }

    // forceIn faces: in the body-force flux (faceFlux()); cells: as a
    // matrix source (exact momentum exchange at an interface, but it drove
    // currents that loosened the granule: validation/momentum)
    if (!coeffs_.forceInFaces)
    {
        SU_.ref().source() -= force_.primitiveField()*mesh.V();
        force_.primitiveFieldRef() = Zero;
        force_.correctBoundaryConditions();
    }
}


void Foam::cloudCoupling::correctParticles
(
    sprayGranuleCloud& cloud,
    const volVectorField& U
) const
{
    // An inactive cloud (solution { active false; }) builds no submodels
    if (!cloud.solution().active())
    {
        return;
    }

    auto* enginePtr =
        dynamic_cast<GranularCollision<sprayGranuleCloud>*>
        (
            &cloud.collision()
        );

    if (enginePtr)
    {
        enginePtr->correctDragVelocities(U);
    }
}


// ************************************************************************* //
