/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::CapillaryForce

Group
    grpLagrangianIntermediateForceSubModels

Description
    Capillary force of the liquid surface on a particle it cuts, eq. 14 of
        \verbatim
        Breinlinger, Hashibon, Kraft (2015).
        Simulation of the spray drying of single granules: the correlation
        between microscopic forces and granule morphology.
        J. Am. Ceram. Soc. 98(6), 1778-1786.
        \endverbatim
        \f[
            \vec{F} = 2 \pi r \sigma \sin(\omega) \sin(\omega + \Theta)
            \hat{n}
        \f]
    with d the depth of the particle centre below the alpha = 0.5 surface
    (positive in the liquid: the paper's h_c = (alpha_b - alpha_p)/|grad
    alpha_p| with its sign reversed, or a reconstructed distance, see
    below), cos(omega) = -d/r and n the unit normal pointing into the
    liquid. This is the corrected reading of the paper's h_c and omega (see
    contactLaws/capillaryForce.H and paper-notes.md): a hydrophilic particle
    comes to rest with its centre at depth r cos(Theta) inside the liquid.
    The force is zero while the surface does not cut the particle (|d| >= r,
    or no gradient of alpha).

    The force is returned as a coupled force (Su): with the cloud's
    solution coupled, its reaction -F dt enters the parcel's cell through
    UTrans, i.e. the cell-averaged coupling of eq. 11.

    The pressure force of eq. 13 is left out, as in the paper (it
    contradicts the cell-averaged coupling, section 2.3).

    How the depth d is obtained (keyword depth):
    - distance (default): the signed distance to the alpha = 0.5 surface,
      reconstructed on the cells near it every time step
      (interface/surfaceDistance.H), stored as capillaryForce:depth.<alpha>,
      interpolated cellPoint (tet-linear; a distance is linear across a
      flat surface, so this is exact there) and n is the gradient of that
      interpolant.
    - linear: the printed d = (alpha_p - 0.5)/|grad alpha_p| with alpha the
      cellPoint interpolant and grad alpha its exact gradient in the
      particle's tet; exact only where alpha is linear over the particle.
    - interpolated: the same formula with fvc::grad(alpha) interpolated like
      alpha (stored as capillaryForce:grad.<alpha>). Point values average
      the peaked gradient of neighbouring cells, so |grad alpha| comes out
      too small and d up to 30-60 % too large.
    validation/capillaryForce measures all three against resolution. When
    the cell is smaller than the particle the alpha band no longer spans
    it, and only the distance method still sees the whole contact range.

    If no solver has registered the alpha field (a frozen-field test with
    a kinematic-only solver), it is read once from the start time and
    stored on the mesh, unchanged thereafter.

Usage
    In \c constant/<cloud>Properties:
    \verbatim
    subModels
    {
        particleForces
        {
            capillary
            {
                alpha       alpha.water;  // liquid volume fraction (1 = liquid)
                theta       60;           // contact angle [deg]
                // sigma    7.07e-3;      // [N/m]; default: transportProperties
                // depth    distance;     // or linear, interpolated
            }
        }
    }
    \endverbatim

    \table
        Property    | Description                              | Required | Default
        alpha       | name of the liquid volume fraction field | no  | alpha.water
        theta       | contact angle Theta, 0 < theta < 180 [deg] | yes |
        sigma       | surface tension, > 0 [N/m]               | no  | sigma of transportProperties
        depth       | distance, linear or interpolated (see above) | no | distance
        coupled     | its reaction acts on the carrier (eq. 11) | no | yes
        interpolationScheme | interpolation of alpha, grad(alpha) when interpolated | no | cellPoint
    \endtable

    sigma, when not given here, is the constant \c sigma entry of the
    registered IOdictionary \c transportProperties (the interFoam mixture),
    plain, dimensioned, or a \c sigma { type constant; sigma ...; } dict.

SourceFiles
    CapillaryForce.C

\*---------------------------------------------------------------------------*/

#ifndef CapillaryForce_H
#define CapillaryForce_H

#include "ParticleForce.H"
#include "interpolation.H"
#include "volFields.H"
#include "pointFields.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class CapillaryForce Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CapillaryForce
:
    public ParticleForce<CloudType>
{
public:

    //- How the depth of the particle centre is obtained
    enum class depthMethod
    {
        distance,       //!< reconstructed signed distance, cellPoint
        linear,         //!< (alpha - 0.5)/|grad alpha| of the tet-linear alpha
        interpolated    //!< the same with fvc::grad(alpha) interpolated
    };

    //- Names of depthMethod
    static const Enum<depthMethod> depthMethodNames;


private:

    // Private data

        //- Name of the liquid volume fraction field [-]
        const word alphaName_;

        //- Contact angle Theta [rad]
        const scalar theta_;

        //- Surface tension [N/m]
        const scalar sigma_;

        //- How the depth is obtained
        const depthMethod depth_;

        //- Interpolation scheme for alpha and grad(alpha) (interpolated)
        const word interpolationScheme_;

        //- Does the reaction act on the carrier (eq. 11)? (coupled yes:
        //  the force is returned by calcCoupled, else by calcNonCoupled)
        const bool coupled_;

        //- The cell field interpolated tet-linearly while cached: the
        //  signed distance [m] (distance) or alpha [-] (linear)
        const volScalarField* tetFieldPtr_;

        //- Its values at the mesh points, as cellPoint has them
        autoPtr<pointScalarField> tetFieldPointPtr_;

        //- Interpolator of alpha at the particle centre (interpolated)
        autoPtr<interpolation<scalar>> alphaInterpPtr_;

        //- Interpolator of grad(alpha) at the particle centre [1/m]
        autoPtr<interpolation<vector>> gradAlphaInterpPtr_;


    // Private Member Functions

        //- Name of the stored grad(alpha) field; not the stock
        //  InterfaceForce's "gradAlpha", which holds grad(alpha(1-alpha))
        word gradAlphaName() const;

        //- Name of the stored signed-distance field
        word depthFieldName() const;

        //- Rebuild the signed distance to the alpha = 0.5 surface [m] in
        //  as many layers of cells as a particle needs (surfaceDistance)
        const volScalarField& updateDepthField(const volScalarField& alpha);

        //- The alpha field: the registered one, or read from the start
        //  time and registered; FatalIOError on the 'alpha' keyword if
        //  neither exists
        const volScalarField& alpha() const;

        //- Read theta [deg] from the coefficients and check it
        scalar readTheta() const;

        //- sigma from the coefficients, else from transportProperties
        scalar readSigma() const;

        //- The tet-linear (cellPoint) value of the cached tet field at the
        //  particle centre and its gradient in the particle's tet
        void tetValue
        (
            const typename CloudType::parcelType& p,
            scalar& value,
            vector& gradient
        ) const;


public:

    //- Runtime type information
    TypeName("capillary");


    // Constructors

        //- Construct from mesh
        CapillaryForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        //- Construct copy
        CapillaryForce(const CapillaryForce& cf);

        //- Construct and return a clone
        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new CapillaryForce<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~CapillaryForce() = default;


    // Member Functions

        // Access

            //- Contact angle [rad]
            scalar theta() const
            {
                return theta_;
            }

            //- Surface tension [N/m]
            scalar sigma() const
            {
                return sigma_;
            }


        // Evaluation

            //- Depth d of the particle centre below the liquid surface and
            //  the unit normal into the liquid (zero without a gradient);
            //  valid between cacheFields(true) and cacheFields(false) [m]
            scalar depth
            (
                const typename CloudType::parcelType& p,
                vector& nHat
            ) const;

            //- Build grad(alpha) and the interpolators (store = true), or
            //  release them (store = false)
            virtual void cacheFields(const bool store);

            //- Is the reaction coupled to the carrier?
            bool coupled() const
            {
                return coupled_;
            }

            //- The capillary force as an explicit force [N]
            forceSuSp force(const typename CloudType::parcelType& p) const;

            //- Capillary force as an explicit non-coupled force (coupled
            //  no) [N]
            virtual forceSuSp calcNonCoupled
            (
                const typename CloudType::parcelType& p,
                const typename CloudType::parcelType::trackingData& td,
                const scalar dt,
                const scalar mass,
                const scalar Re,
                const scalar muc
            ) const;

            //- Capillary force as an explicit coupled force (coupled yes) [N]
            virtual forceSuSp calcCoupled
            (
                const typename CloudType::parcelType& p,
                const typename CloudType::parcelType::trackingData& td,
                const scalar dt,
                const scalar mass,
                const scalar Re,
                const scalar muc
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CapillaryForce.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
