/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "granuleMotion.H"
#include "symmTensor.H"
#include "SortableList.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granuleMotion::granuleMotion(const sprayGranuleCloud& cloud)
:
    n(0),
    X(Zero),
    V(Zero),
    Omega(Zero),
    rmsU(0),
    rmsResidual(0),
    p99(0),
    maxU(0)
{
    scalar M = 0;
    vector MX(Zero);
    vector P(Zero);
    scalar mU2 = 0;
    scalarList speeds(cloud.size());
    label k = 0;
    for (const auto& p : cloud)
    {
        const scalar m = p.nParticle()*p.mass();
        M += m;
        MX += m*p.position();
        P += m*p.U();
        mU2 += m*magSqr(p.U());
        speeds[k++] = mag(p.U());
    }
    n = returnReduce(cloud.size(), sumOp<label>());
    reduce(M, sumOp<scalar>());
    if (!(M > 0))
    {
        return;
    }
    X = returnReduce(MX, sumOp<vector>())/M;
    V = returnReduce(P, sumOp<vector>())/M;

    // Angular momentum and inertia of the centres about X, relative to V
    vector L(Zero);
    symmTensor I(Zero);
    for (const auto& p : cloud)
    {
        const scalar m = p.nParticle()*p.mass();
        const vector r(p.position() - X);
        L += m*(r ^ (p.U() - V));
        I += m*(magSqr(r)*symmTensor::I - sqr(r));
    }
    reduce(L, sumOp<vector>());
    reduce(I, sumOp<symmTensor>());
    if (det(I) > VSMALL*pow3(tr(I)))
    {
        Omega = inv(I) & L;
    }

    // The rigid parts are orthogonal to the residual in the mass-weighted
    // sense: its energy is what is left
    reduce(mU2, sumOp<scalar>());
    rmsU = sqrt(mU2/M);
    const scalar rigid2 = M*magSqr(V) + (Omega & L);
    rmsResidual = sqrt(max(mU2 - rigid2, scalar(0))/M);

    // Percentile of the speeds over all processors
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = speeds;
    Pstream::gatherList(all);
    if (Pstream::master())
    {
        SortableList<scalar> s
        (
            ListListOps::combine<scalarList>(all, accessOp<scalarList>())
        );
        if (s.size())
        {
            p99 = s[min(s.size() - 1, label(0.99*s.size()))];
            maxU = s.last();
        }
    }
    Pstream::scatter(p99);
    Pstream::scatter(maxU);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granuleMotion::write(Ostream& os) const
{
    os  << "Granule motion: N " << n << ", drift " << mag(V)
        << " m/s, spin " << mag(Omega) << " rad/s, rms speed " << rmsU
        << " m/s, rms residual " << rmsResidual << " m/s, p99 speed "
        << p99 << " m/s, max speed " << maxU << " m/s, centre " << X
        << endl;
}


// ************************************************************************* //
