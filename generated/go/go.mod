module snmotion/snm

go 1.21
