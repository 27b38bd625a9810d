#,daftc.
map: .>5 