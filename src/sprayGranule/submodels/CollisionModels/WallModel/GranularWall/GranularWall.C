/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "GranularWall.H"
#include "parcelAlpha.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::GranularWall<CloudType>::evaluateSite
(
    typename CloudType::parcelType& p,
    const point& site,
    const WallSiteData<vector>& data,
    const bool cohesion
) const
{
    const scalar r = pREff(p);

    contactLaws::contactGeometry g = contactLaws::makeWallContactGeometry
    (
        p.position(),
        site,
        r,
        p.U(),
        p.omega(),
        data.wallData()
    );

    if (g.h <= 0)
    {
        return;
    }

    if (!cohesion)
    {
        g.area = 0;
    }

    steps_.noteContact(g, p.mass());

    // The wall record is keyed by the site's position relative to the
    // particle, as in OpenFOAM's wall models
    vector& xi =
        p.collisionRecords().matchWallRecord(site - p.position(), r)
       .collisionData();

    const scalar alpha = parcelAlpha(p);

    const contactLaws::contactForce cf = contactLaws::contactLaw
    (
        g,
        coeffs_.parameters(alpha, alpha),
        this->owner().mesh().time().deltaTValue(),
        xi
    );

    p.f() += cf.total();
    p.torque() += (-r*g.n) ^ cf.Ft;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::GranularWall<CloudType>::GranularWall
(
    const dictionary& dict,
    CloudType& cloud
)
:
    WallModel<CloudType>(dict, cloud, typeName),
    coeffs_(this->coeffDict()),
    steps_(coeffs_)
{
    // The rolling resistance is a particle-pair torque of the
    // granularCollision engine; a wall would ignore it
    if (coeffs_.rollingResistance() != rollingLoad::none)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry 'rollingResistance' in dictionary "
            << this->coeffDict().name() << " is not applied at walls:"
            << " granularWall supports rollingResistance none only"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::GranularWall<CloudType>::pREff
(
    const typename CloudType::parcelType& p
) const
{
    return 0.5*p.d();
}


template<class CloudType>
bool Foam::GranularWall<CloudType>::controlsTimestep() const
{
    return true;
}


template<class CloudType>
Foam::label Foam::GranularWall<CloudType>::nSubCycles() const
{
    // Against a wall m* = m and rBar = r; the relative speed is the
    // particle's own
    return steps_.nSubCycles(typeName, this->owner(), true);
}


template<class CloudType>
void Foam::GranularWall<CloudType>::evaluateWall
(
    typename CloudType::parcelType& p,
    const List<point>& flatSitePoints,
    const List<WallSiteData<vector>>& flatSiteData,
    const List<point>& sharpSitePoints,
    const List<WallSiteData<vector>>& sharpSiteData
) const
{
    forAll(flatSitePoints, sitei)
    {
        evaluateSite(p, flatSitePoints[sitei], flatSiteData[sitei], true);
    }

    forAll(sharpSitePoints, sitei)
    {
        evaluateSite(p, sharpSitePoints[sitei], sharpSiteData[sitei], false);
    }
}


// ************************************************************************* //
