// Evaporation source of eq. 5 (constant/evaporationProperties)
autoPtr<evaporationModel> evaporation
(
    evaporationModel::New(alpha1, rho1)
);
