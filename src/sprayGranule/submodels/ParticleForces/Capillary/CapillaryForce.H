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
        between the porosity of the granules and the ceramic suspension
        properties. J. Am. Ceram. Soc. 98(6), 1778-1786.
        \endverbatim
        \f[
            \vec{F} = 2 \pi r \sigma \sin(\omega) \sin(\omega + \Theta)
            \hat{n}
        \f]
    with alpha and grad(alpha) interpolated to the particle centre (cellPoint
    by default), the depth of the centre below the surface
    d = (alpha_p - 0.5)/|grad alpha_p| (positive in the liquid),
    cos(omega) = -d/r and n = grad(alpha)/|grad(alpha)| pointing into the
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

    The depth is linearised from the local alpha profile, so the law is only
    as good as that profile is linear over the particle: a band of
    0 < alpha < 1 at least as wide as the particle (cell size >~ r) is
    needed; see validation/capillaryForce for the error against resolution.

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
            }
        }
    }
    \endverbatim

    \table
        Property    | Description                              | Required | Default
        alpha       | name of the liquid volume fraction field | no  | alpha.water
        theta       | contact angle Theta, 0 < theta < 180 [deg] | yes |
        sigma       | surface tension, > 0 [N/m]               | no  | sigma of transportProperties
        gradient    | consistent or interpolated (see below) | no | consistent
        interpolationScheme | interpolation of alpha, grad(alpha) when interpolated | no | cellPoint
    \endtable

    gradient:
    - consistent: alpha is the cellPoint interpolant (tet-linear between
      the cell centre and the point values) and grad(alpha) its exact
      gradient in the particle's tet, so that d is the distance to where
      that same linear alpha reaches 0.5;
    - interpolated: fvc::grad(alpha) (stored as
      capillaryForce:grad.<alpha>) interpolated like alpha. The point
      values of the gradient average the peaked gradient of neighbouring
      cells, so |grad alpha| comes out too small away from the cell
      centres and the depth up to 30-50 % too large (measured in
      validation/capillaryForce); kept for comparison.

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

    //- How grad(alpha) at the particle is obtained
    enum class gradientMethod
    {
        consistent,     //!< gradient of the cellPoint alpha in the tet
        interpolated    //!< fvc::grad(alpha), interpolated like alpha
    };

    //- Names of gradientMethod
    static const Enum<gradientMethod> gradientMethodNames;


private:

    // Private data

        //- Name of the liquid volume fraction field [-]
        const word alphaName_;

        //- Contact angle Theta [rad]
        const scalar theta_;

        //- Surface tension [N/m]
        const scalar sigma_;

        //- How grad(alpha) at the particle is obtained
        const gradientMethod gradient_;

        //- Interpolation scheme for alpha and grad(alpha) (interpolated)
        const word interpolationScheme_;

        //- The alpha field while cached
        const volScalarField* alphaPtr_;

        //- alpha at the mesh points, as cellPoint has it (consistent)
        autoPtr<pointScalarField> alphaPointPtr_;

        //- Interpolator of alpha at the particle centre (interpolated)
        autoPtr<interpolation<scalar>> alphaInterpPtr_;

        //- Interpolator of grad(alpha) at the particle centre [1/m]
        autoPtr<interpolation<vector>> gradAlphaInterpPtr_;


    // Private Member Functions

        //- Name of the stored grad(alpha) field; not the stock
        //  InterfaceForce's "gradAlpha", which holds grad(alpha(1-alpha))
        word gradAlphaName() const;

        //- The alpha field: the registered one, or read from the start
        //  time and registered; FatalIOError on the 'alpha' keyword if
        //  neither exists
        const volScalarField& alpha() const;

        //- Read theta [deg] from the coefficients and check it
        scalar readTheta() const;

        //- sigma from the coefficients, else from transportProperties
        scalar readSigma() const;

        //- alpha [-] and grad(alpha) [1/m] at the particle centre
        void alphaAndGradient
        (
            const typename CloudType::parcelType& p,
            scalar& alphaP,
            vector& gradAlphaP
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

            //- Capillary force as an explicit coupled force [N]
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
