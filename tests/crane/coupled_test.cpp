// Coupled crane-vessel tests: written once the VesselModel and gunnerus_dp.json are in.
