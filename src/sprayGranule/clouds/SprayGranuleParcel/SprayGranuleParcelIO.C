/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "SprayGranuleParcel.H"
#include "IOstreams.H"
#include "IOField.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class ParcelType>
Foam::string Foam::SprayGranuleParcel<ParcelType>::propertyList_ =
    Foam::SprayGranuleParcel<ParcelType>::propertyList();


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::SprayGranuleParcel<ParcelType>::SprayGranuleParcel
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    ParcelType(mesh, is, readFields, newFormat),
    alpha_(-1)
{
    if (readFields)
    {
        // A scalar token in ASCII and binary alike (the base layers write
        // raw blocks in binary; one more token after them is unambiguous)
        is >> alpha_;
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
template<class CloudType>
void Foam::SprayGranuleParcel<ParcelType>::readFields(CloudType& c)
{
    ParcelType::readFields(c);

    IOobject io(c.fieldIOobject("alpha", IOobject::MUST_READ));

    if (!io.typeHeaderOk<IOField<scalar>>(true))
    {
        // Restart from a stock colliding cloud: alpha is set on the
        // first move, before the first collision
        for (SprayGranuleParcel<ParcelType>& p : c)
        {
            p.alpha_ = -1;
        }
        return;
    }

    IOField<scalar> alpha(io, c.size() > 0);
    c.checkFieldIOobject(c, alpha);

    label i = 0;
    for (SprayGranuleParcel<ParcelType>& p : c)
    {
        p.alpha_ = alpha[i];
        ++i;
    }
}


template<class ParcelType>
template<class CloudType>
void Foam::SprayGranuleParcel<ParcelType>::writeFields(const CloudType& c)
{
    ParcelType::writeFields(c);

    const label np = c.size();

    IOField<scalar> alpha(c.fieldIOobject("alpha", IOobject::NO_READ), np);

    label i = 0;
    for (const SprayGranuleParcel<ParcelType>& p : c)
    {
        alpha[i] = p.alpha_;
        ++i;
    }

    alpha.write(np > 0);
}


template<class ParcelType>
void Foam::SprayGranuleParcel<ParcelType>::writeProperties
(
    Ostream& os,
    const wordRes& filters,
    const word& delim,
    const bool namesOnly
) const
{
    ParcelType::writeProperties(os, filters, delim, namesOnly);

    ParcelType::writeProperty(os, "alpha", alpha_, namesOnly, delim, filters);
}


template<class ParcelType>
template<class CloudType>
void Foam::SprayGranuleParcel<ParcelType>::readObjects
(
    CloudType& c,
    const objectRegistry& obr
)
{
    ParcelType::readObjects(c, obr);

    if (!c.size())
    {
        return;
    }

    const auto& alpha = cloud::lookupIOField<scalar>("alpha", obr);

    label i = 0;
    for (SprayGranuleParcel<ParcelType>& p : c)
    {
        p.alpha_ = alpha[i];
        ++i;
    }
}


template<class ParcelType>
template<class CloudType>
void Foam::SprayGranuleParcel<ParcelType>::writeObjects
(
    const CloudType& c,
    objectRegistry& obr
)
{
    ParcelType::writeObjects(c, obr);

    const label np = c.size();

    auto& alpha = cloud::createIOField<scalar>("alpha", np, obr);

    label i = 0;
    for (const SprayGranuleParcel<ParcelType>& p : c)
    {
        alpha[i] = p.alpha_;
        ++i;
    }
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

template<class ParcelType>
Foam::Ostream& Foam::operator<<
(
    Ostream& os,
    const SprayGranuleParcel<ParcelType>& p
)
{
    os  << static_cast<const ParcelType&>(p)
        << token::SPACE << p.alpha_;

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
