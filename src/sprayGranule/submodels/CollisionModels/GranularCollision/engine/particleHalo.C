/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "particleHalo.H"
#include "boundBox.H"
#include "Pstream.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleHalo::select
(
    demParticles& p,
    verletList& list,
    const scalar skin,
    const scalar rMaxAll
)
{
    const label n = p.nOwn;
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    // The halo indices change: keep the histories of the current own-halo
    // pairs by identity
    list.stashHaloHistories(p);

    // The boxes of every processor's own DEM positions
    List<boundBox> bbs(nProcs, boundBox::invertedBox);
    for (label i = 0; i < n; ++i)
    {
        bbs[me].add(p.x[i]);
    }
    Pstream::gatherList(bbs);
    Pstream::scatterList(bbs);

    send_.setSize(nProcs);
    recvStart_.setSize(nProcs);
    recvSize_.setSize(nProcs);
    sendBuf_.setSize(nProcs);
    recvBuf_.setSize(nProcs);
    recvStart_ = 0;
    recvSize_ = 0;

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        send_[proci].clear();
        if (proci == me)
        {
            continue;
        }

        const boundBox& bb = bbs[proci];
        if (bb.valid())
        {
            for (label i = 0; i < n; ++i)
            {
                // Distance to the box; a partner of i there is at least
                // that far, and a pair of the list closer than
                // r_i + r_j + skin
                const vector dMin(bb.min() - p.x[i]);
                const vector dMax(p.x[i] - bb.max());
                const vector d
                (
                    max(scalar(0), max(dMin.x(), dMax.x())),
                    max(scalar(0), max(dMin.y(), dMax.y())),
                    max(scalar(0), max(dMin.z(), dMax.z()))
                );
                const scalar cut = p.r[i] + rMaxAll + skin;
                if (magSqr(d) < cut*cut)
                {
                    send_[proci].append(i);
                }
            }
        }

        const DynamicList<label>& send = send_[proci];
        List<haloParticle> buf(send.size());
        forAll(send, k)
        {
            const label i = send[k];
            buf[k] =
                haloParticle
                {
                    p.id[i], p.x[i], p.v[i], p.w[i],
                    p.r[i], p.invM[i], p.invI[i], p.alpha[i]
                };
        }
        sendBuf_[proci].setSize(3*send.size() + 1);

        UOPstream str(proci, pBufs);
        str << buf.size();
        if (buf.size())
        {
            str.write
            (
                reinterpret_cast<const char*>(buf.cdata()),
                buf.size()*sizeof(haloParticle)
            );
        }
    }
    pBufs.finishedSends();

    // Every processor's halo read first, so that the arrays take them at
    // their size
    List<List<haloParticle>> bufs(nProcs);
    label nHalo = 0;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        UIPstream str(proci, pBufs);
        label m = 0;
        str >> m;
        recvSize_[proci] = m;
        recvBuf_[proci].setSize(3*m + 1);
        if (m)
        {
            bufs[proci].setSize(m);
            str.read
            (
                reinterpret_cast<char*>(bufs[proci].data()),
                m*sizeof(haloParticle)
            );
        }
        nHalo += m;
    }
    p.dropHalos(nHalo);

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        recvStart_[proci] = p.size();
        for (const haloParticle& h : bufs[proci])
        {
            p.id.append(h.id);
            p.x.append(h.x);
            p.v.append(h.v);
            p.w.append(h.w);
            p.r.append(h.r);
            p.invM.append(h.invM);
            p.invI.append(h.invI);
            p.alpha.append(h.alpha);
        }
    }
}


bool Foam::particleHalo::update(demParticles& p, const bool rebuild)
{
    // The sizes are known from the last selection: raw non-blocking
    // messages, no size exchange. Every processor sends to every other
    // one (an empty halo still carries the flag), so the one exchange is
    // also the reduction of the rebuild flags: one synchronisation per
    // sub-step (the processors are few here)
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label start = UPstream::nRequests();

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci != me)
        {
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking,
                proci,
                reinterpret_cast<char*>(recvBuf_[proci].data()),
                recvBuf_[proci].byteSize()
            );
        }
    }

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        const DynamicList<label>& send = send_[proci];
        List<vector>& buf = sendBuf_[proci];
        buf[0] = vector(rebuild ? 1 : 0, 0, 0);
        forAll(send, k)
        {
            const label i = send[k];
            buf[3*k + 1] = p.x[i];
            buf[3*k + 2] = p.v[i];
            buf[3*k + 3] = p.w[i];
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking,
            proci,
            reinterpret_cast<const char*>(buf.cdata()),
            buf.byteSize()
        );
    }

    UPstream::waitRequests(start);

    bool any = rebuild;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        const List<vector>& buf = recvBuf_[proci];
        any = any || buf[0].x() > 0.5;
        const label j0 = recvStart_[proci];
        for (label k = 0; k < recvSize_[proci]; ++k)
        {
            p.x[j0 + k] = buf[3*k + 1];
            p.v[j0 + k] = buf[3*k + 2];
            p.w[j0 + k] = buf[3*k + 3];
        }
    }

    return any;
}


// ************************************************************************* //
