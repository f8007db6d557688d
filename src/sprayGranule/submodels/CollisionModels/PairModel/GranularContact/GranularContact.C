/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "GranularContact.H"
#include "parcelAlpha.H"
#include "pointBins.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::GranularContact<CloudType>::GranularContact
(
    const dictionary& dict,
    CloudType& cloud
)
:
    PairModel<CloudType>(dict, cloud, typeName),
    coeffs_(this->coeffDict()),
    steps_(coeffs_),
    started_(false)
{
    // What only the granularCollision engine has: the overlap history of
    // cohesionArea maximum (the stock collision records hold one vector per
    // pair, the tangential history) and each particle's capillary depth
    // (wetness immersion), and the rolling resistance
    const auto refuse = [this](const char* entry, const char* reason)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry '" << entry << "' in dictionary "
            << this->coeffDict().name() << " needs the granularCollision"
            << " engine (collisionModel granularCollision), which " << reason
            << exit(FatalIOError);
    };
    if (coeffs_.cohesionAreaMaximum())
    {
        refuse
        (
            "cohesionArea maximum",
            "keeps each contact's largest overlap; the pairCollision path"
            " supports cohesionArea current only"
        );
    }
    if (coeffs_.wetnessImmersion())
    {
        refuse
        (
            "wetness immersion",
            "has each particle's capillary depth; the pairCollision path"
            " supports wetness cell only"
        );
    }
    if (coeffs_.rollingResistance() != rollingLoad::none)
    {
        refuse
        (
            "rollingResistance",
            "applies the rolling torque; the pairCollision path supports"
            " rollingResistance none only"
        );
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::GranularContact<CloudType>::noteInitialOverlaps() const
{
    typedef typename CloudType::parcelType parcelType;
    const CloudType& cloud = this->owner();
    if (cloud.size() < 2)
    {
        return;
    }

    DynamicList<const parcelType*> ps(cloud.size());
    pointField x(cloud.size());
    scalar dMax = 0;
    for (const parcelType& p : cloud)
    {
        x[ps.size()] = p.position();
        dMax = max(dMax, p.d());
        ps.append(&p);
    }

    pointBins bins(pointBins::covering(boundBox(x, false), dMax, x.size()));
    bins.build(x);
    bins.forAllPairsWithin
    (
        x,
        [&](const label i, const label j)
        {
            return 0.5*(ps[i]->d() + ps[j]->d());
        },
        [&](const label i, const label j)
        {
            const parcelType& pA = *ps[i];
            const parcelType& pB = *ps[j];
            steps_.noteContact
            (
                contactLaws::makeContactGeometry
                (
                    pA.position(), pB.position(),
                    0.5*pA.d(), 0.5*pB.d(),
                    Zero, Zero, Zero, Zero
                ),
                pA.mass()*pB.mass()/(pA.mass() + pB.mass())
            );
        }
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::GranularContact<CloudType>::controlsTimestep() const
{
    return true;
}


template<class CloudType>
Foam::label Foam::GranularContact<CloudType>::nSubCycles() const
{
    // Smallest pair of the smallest particles: m* = m/2, rBar = r/2; the
    // worst relative speed is twice the largest surface speed
    if (!started_)
    {
        noteInitialOverlaps();
        started_ = true;
    }

    return steps_.nSubCycles(typeName, this->owner(), false);
}


template<class CloudType>
void Foam::GranularContact<CloudType>::evaluatePair
(
    typename CloudType::parcelType& pA,
    typename CloudType::parcelType& pB
) const
{
    const contactLaws::contactGeometry g = contactLaws::makeContactGeometry
    (
        pA.position(),
        pB.position(),
        0.5*pA.d(),
        0.5*pB.d(),
        pA.U(),
        pB.U(),
        pA.omega(),
        pB.omega()
    );

    if (g.h <= 0)
    {
        // Not touching: leaving the records unaccessed lets PairCollision
        // drop them, so the history restarts at the next contact
        return;
    }

    steps_.noteContact(g, pA.mass()*pB.mass()/(pA.mass() + pB.mass()));

    vector& xiAB =
        pA.collisionRecords().matchPairRecord
        (
            pB.origProc(),
            pB.origId()
        ).collisionData();

    const contactLaws::contactForce cf = contactLaws::contactLaw
    (
        g,
        coeffs_.parameters(parcelAlpha(pA), parcelAlpha(pB)),
        this->owner().mesh().time().deltaTValue(),
        xiAB
    );

    // B's record must be taken after A's reference is used: matchPairRecord
    // may append to B's list (not A's), so xiAB stays valid
    pB.collisionRecords().matchPairRecord
    (
        pA.origProc(),
        pA.origId()
    ).collisionData() = -xiAB;

    const scalar c = this->forceCoeff(pA, pB);
    const vector F(c*cf.total());
    const vector Ft(c*cf.Ft);

    pA.f() += F;
    pB.f() -= F;

    // Both contact arms point from the centre to the contact plane
    pA.torque() += (-g.rI*g.n) ^ Ft;
    pB.torque() += (-g.rJ*g.n) ^ Ft;
}


// ************************************************************************* //
