/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "PackingDensity.H"
#include "ListListOps.H"
#include "OSspecific.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PackingDensity<CloudType>::PackingDensity
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    opts_(),
    profile_
    (
        sprayGranule::readBoolOrDefault(this->coeffDict(), "profile", false)
    ),
    minParticles_
    (
        sprayGranule::readLabelInRangeOrDefault
        (
            this->coeffDict(), "minParticles", 4, 4, labelMax,
            "whole number minParticles >= 4 (a hull needs 4 points)"
        )
    ),
    filePtr_()
{
    const dictionary& cd = this->coeffDict();
    // A shift beyond a diameter (2 radii) is no hull of the granule: 1e300
    // gave an infinite hull
    opts_.shiftFactor = sprayGranule::readScalarInRangeOrDefault
    (
        cd, "shiftFactor", 0.5, 0, true, 2, true,
        "0 <= shiftFactor <= 2 (hull points moved out by shiftFactor r)"
    );
    // shiftMethodFromName's own error names neither keyword nor file
    const word method(cd.getOrDefault<word>("shiftMethod", "normal"));
    if (method != "normal" && method != "radial")
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'shiftMethod' = " << method << " in dictionary "
            << cd.name() << " is not one of (normal radial)"
            << exit(FatalIOError);
    }
    opts_.method = granuleGeometry::shiftMethodFromName(method);
    opts_.threshold = sprayGranule::readScalarInRangeOrDefault
    (
        cd, "threshold", 0.75, 0, false, 1, false, "0 < threshold < 1"
    );
    opts_.clusterTolerance = sprayGranule::readScalarInRangeOrDefault
    (
        cd, "clusterTolerance", 0.02, 0, true, 1, true,
        "0 <= clusterTolerance <= 1 (touching: gap below it times r_i + r_j)"
    );
}


template<class CloudType>
Foam::PackingDensity<CloudType>::PackingDensity
(
    const PackingDensity<CloudType>& pd
)
:
    CloudFunctionObject<CloudType>(pd),
    opts_(pd.opts_),
    profile_(pd.profile_),
    minParticles_(pd.minParticles_),
    filePtr_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::PackingDensity<CloudType>::write()
{
    const CloudType& cloud = this->owner();

    pointField localX(cloud.size());
    scalarField localD(cloud.size());
    label i = 0;
    for (const parcelType& p : cloud)
    {
        localX[i] = p.position();
        localD[i] = p.d();
        ++i;
    }

    List<pointField> allX(Pstream::nProcs());
    List<scalarField> allD(Pstream::nProcs());
    allX[Pstream::myProcNo()] = localX;
    allD[Pstream::myProcNo()] = localD;
    Pstream::gatherList(allX);
    Pstream::gatherList(allD);

    if (!Pstream::master())
    {
        return;
    }

    const pointField x
    (
        ListListOps::combine<pointField>(allX, accessOp<pointField>())
    );
    const scalarField radii
    (
        0.5*ListListOps::combine<scalarField>(allD, accessOp<scalarField>())
    );

    if (x.size() < minParticles_)
    {
        return;
    }

    if (!filePtr_.valid())
    {
        // Appending keeps the series of a restarted run in one file
        mkDir(this->outputDir());
        const fileName file(this->outputDir()/"packingDensity.dat");
        const bool isNew = !isFile(file);
        filePtr_.reset
        (
            new OFstream
            (
                file,
                IOstream::ASCII,
                IOstream::currentVersion,
                IOstream::UNCOMPRESSED,
                true
            )
        );
        if (isNew)
        {
            filePtr_()
                << "# time N packingDensity hullVolume particleVolume"
                << " outerRadius coreRadius shellThickness"
                << " nCluster packingDensityCluster" << nl
                << "# shiftFactor " << opts_.shiftFactor << " shiftMethod "
                << granuleGeometry::shiftMethodName(opts_.method)
                << " threshold " << opts_.threshold << nl;
        }
    }

    scalar outer = 0, core = 0, shell = 0;
    granuleGeometry::packingResult pack;
    if (profile_)
    {
        const granuleGeometry::analysisResult res =
            granuleGeometry::analyse(x, radii, opts_);
        pack = res.packing;
        outer = res.extents.outerRadius;
        core = res.extents.coreRadius;
        shell = res.extents.shellThickness;
    }
    else
    {
        pack = granuleGeometry::packingDensity
        (
            x, radii, opts_.shiftFactor, opts_.method
        );
        forAll(x, j)
        {
            outer = max(outer, mag(x[j] - pack.centre) + radii[j]);
        }
        shell = outer;
    }

    // The largest cluster of touching particles: the granule without the
    // particles that came off it (meaningful once dry: while wet, the
    // suspension's particles float apart and are not in it)
    const granuleGeometry::clusterPacking cluster
    (
        granuleGeometry::largestClusterPacking
        (
            x, radii, opts_.clusterTolerance, opts_.shiftFactor, opts_.method
        )
    );

    const scalar t = cloud.db().time().value();
    filePtr_()
        << t << ' ' << x.size() << ' ' << pack.density << ' '
        << pack.hullVolume << ' ' << pack.particleVolume << ' '
        << outer << ' ' << core << ' ' << shell << ' '
        << cluster.nParticles << ' ' << cluster.density << endl;

    Info<< "    " << this->modelName() << ": N " << x.size()
        << " packing density " << pack.density << ", largest cluster "
        << cluster.nParticles << " packing density " << cluster.density << nl;
}


// ************************************************************************* //
