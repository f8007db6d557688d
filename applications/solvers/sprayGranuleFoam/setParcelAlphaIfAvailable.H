// Parcels carry the liquid fraction at their position, so that contacts
// (effective cohesion, eqs. 15-16) know it for every pair, including pairs
// across processor boundaries. Available once the cloud's parcel type has
// an alpha member (SPRAYGRANULE_PARCEL_ALPHA is defined by its header).
#ifdef SPRAYGRANULE_PARCEL_ALPHA
    setParcelAlpha(cloud, alpha1);
#endif
