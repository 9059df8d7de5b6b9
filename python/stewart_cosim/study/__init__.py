"""The uncertainty study over drawn plants, the robust tuning of the controllers' gains,
their command lines and report sections, and the Dask cluster both run on."""
