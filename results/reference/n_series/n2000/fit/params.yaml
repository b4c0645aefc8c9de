format: anisogran-model-parameters
format_version: 1
tool: fit
tool_version: 0.1.0
command_line: build/bin/fit --compression results/n2000/mean/compress/w3/unloading.h5
  --moduli results/n2000/r1/path/w3/nu0.691.h5 results/n2000/r1/path/w3/nu0.706.h5
  results/n2000/r1/path/w3/nu0.75.h5 results/n2000/r1/path/w3/nu0.781.h5 results/n2000/r1/path/w3/nu0.812.h5
  results/n2000/r2/path/w3/nu0.691.h5 results/n2000/r2/path/w3/nu0.706.h5 results/n2000/r2/path/w3/nu0.75.h5
  results/n2000/r2/path/w3/nu0.781.h5 results/n2000/r2/path/w3/nu0.812.h5 --shear
  results/n2000/r1/shear/w3/nu0.691/series.h5 results/n2000/r1/shear/w3/nu0.706/series.h5
  results/n2000/r1/shear/w3/nu0.75/series.h5 results/n2000/r1/shear/w3/nu0.781/series.h5
  results/n2000/r1/shear/w3/nu0.812/series.h5 results/n2000/r2/shear/w3/nu0.691/series.h5
  results/n2000/r2/shear/w3/nu0.706/series.h5 results/n2000/r2/shear/w3/nu0.75/series.h5
  results/n2000/r2/shear/w3/nu0.781/series.h5 results/n2000/r2/shear/w3/nu0.812/series.h5
  --plateau-strain-from 0.2 --scene config/scenes/paper.yaml --out results/n2000/fit/pooled/params.yaml
  --out-h5 results/n2000/fit/pooled/params.h5 --table results/n2000/fit/pooled/table
created: 2026-12-24 05:26:14+00:00
parent_sha256:
  config/scenes/paper.yaml: d2274005782d74094d1fd92fc8e9964b61bba18487a542d63746b550bf25327a
  results/n2000/mean/compress/w3/unloading.h5: f756713b55a9253d2370077b2b9c2ce5be819a1bc08ecb09dc2f2dbf79dd4fb0
  results/n2000/r1/path/w3/nu0.691.h5: ab7a732887372c0f30d1af8d128fce1ae120804c0c9ae85921b142224dc173b7
  results/n2000/r1/path/w3/nu0.706.h5: 384c0a2ccade0b40399ba5f03e262ca577c4961e76f9b1551bc3022351025731
  results/n2000/r1/path/w3/nu0.75.h5: d8236013a73ff85a86ec3e68cbc170de3b4d13613d2d28fab5caed05c63bf9d1
  results/n2000/r1/path/w3/nu0.781.h5: eac6ffac8ca995947ab2dfcfb67b3629796ed0f90b31ef4299e908581c765615
  results/n2000/r1/path/w3/nu0.812.h5: 70e337f80a10fbee1fefa10edac7071ac64933d6d2253e7554ce6c80df0eacc5
  results/n2000/r1/shear/w3/nu0.691/series.h5: 7ddb937346ebff2792a5a34bc6aacdfb5049ce3f92beae397f658f059462e149
  results/n2000/r1/shear/w3/nu0.706/series.h5: ac601ab75296d11de3cefb493b861801db2202194d8f9f46b97c7ef976876e01
  results/n2000/r1/shear/w3/nu0.75/series.h5: 0df3879df5cf5b4518a7f690db2ea409dbe84ef88ab2f24ad6e11713e8eafb06
  results/n2000/r1/shear/w3/nu0.781/series.h5: 619d639d916b20584d747c0455e0479e4f117aafc6e1d77c8f6ee073430a2a83
  results/n2000/r1/shear/w3/nu0.812/series.h5: d0788ee2c4f5cc4bb0cb940e6595afeb836908c196911ea34ea537f13e363f33
  results/n2000/r2/path/w3/nu0.691.h5: 2eb13ab55dac3e0fbe6e9382cace56147014c9428b222fd9a2fcfa3f28d0a90f
  results/n2000/r2/path/w3/nu0.706.h5: bba8095bab47b8bcb4ff254a30290ebaec80f04ff9eca2d3349b656566fdb583
  results/n2000/r2/path/w3/nu0.75.h5: 4a6e92a5d1b647e439c2f316d7e6c6f561bc7a8e47df1553af3653dc14024b24
  results/n2000/r2/path/w3/nu0.781.h5: 12ff146f33d6b829ca5269dedca20680bce29570576d0bb20ff74c2794d34809
  results/n2000/r2/path/w3/nu0.812.h5: 6d80092f459d6d32cb70c7489fdd554f0e1d008deb8e74fea6c004099809b583
  results/n2000/r2/shear/w3/nu0.691/series.h5: 1bb645b13703e4590189c762ace54d2b58b551d2bae81c63c4025d1ae33563cd
  results/n2000/r2/shear/w3/nu0.706/series.h5: 83da16ad97fb3b44b7edf62d7fa89cb46080ebf265d1c20ff2133f4152cc0ca2
  results/n2000/r2/shear/w3/nu0.75/series.h5: 5e7a89dfa7ad190764521330d632732b38fdd097e0374281748c0bc9766086db
  results/n2000/r2/shear/w3/nu0.781/series.h5: 68244cd67b8a254131ba39088676173af7e25deaa459a938bd2151469f3cc73c
  results/n2000/r2/shear/w3/nu0.812/series.h5: f4b0830cae7c1909da6218fff9ae538bbc597d2184ed584672d5eee31cf4e4ba
calibration: paper
model:
  compression:
    nu_c: 0.6647348031063949
    C0: 5.891834843527852
    C1: 8.38015739587388
    alpha: 0.5673024381458365
    phi_c: 0.15201971238364906
    phi_v: 17.204230041681903
    g3: 1.22
  bulk_modulus:
    p0: 0.039826158912548995
    gamma_p: 0.03495260812536748
    nu_c: 0.658
    g3: 1.22
    pressure_exponent: 1
  a_I: 0.9038456379734711
  a_II: 1.0348277531763899
  shear_modulus:
    ratio_max: 0.559901095523536
    fabric_min: 4.010717245224589
    fabric_scale: 2.4041875381435243
    g_I: 194.49201609235502
  shear_evolution:
  - volume_fraction: 0.6909999999999996
    s_dev_max: 0.16385019574267612
    F_dev_max: 0.12065328162144251
    beta_F: 55.327903787514195
  - volume_fraction: 0.7059999999999997
    s_dev_max: 0.18152853399393273
    F_dev_max: 0.1445375523215766
    beta_F: 31.068043795950025
  - volume_fraction: 0.7500000000000001
    s_dev_max: 0.12536030700061832
    F_dev_max: 0.08111727895172281
    beta_F: 68.61944636006814
  - volume_fraction: 0.781
    s_dev_max: 0.12481870870532015
    F_dev_max: 0.06527201300837907
    beta_F: 64.1880584364724
  - volume_fraction: 0.8119999999999998
    s_dev_max: 0.11601490673475101
    F_dev_max: 0.05266118813531627
    beta_F: 26.98243308218321
  s_dev_max_vs_nu:
    at_jamming: 0.19513686184270512
    decay: 2.4082365472512586
    nu_c: 0.658
  F_dev_max_vs_nu:
    at_jamming: 0.17691987300982626
    decay: 5.147945911590594
    nu_c: 0.658
  beta_F_vs_nu:
    at_jamming: 52.9459752198987
    decay: 0.5350595837938426
    nu_c: 0.658
calibrations:
  paper:
    model:
      compression:
        nu_c: 0.6647348031063949
        C0: 5.891834843527852
        C1: 8.38015739587388
        alpha: 0.5673024381458365
        phi_c: 0.15201971238364906
        phi_v: 17.204230041681903
        g3: 1.22
      bulk_modulus:
        p0: 0.039826158912548995
        gamma_p: 0.03495260812536748
        nu_c: 0.658
        g3: 1.22
        pressure_exponent: 1
      a_I: 0.9038456379734711
      a_II: 1.0348277531763899
      shear_modulus:
        ratio_max: 0.559901095523536
        fabric_min: 4.010717245224589
        fabric_scale: 2.4041875381435243
        g_I: 194.49201609235502
      shear_evolution:
      - volume_fraction: 0.6909999999999996
        s_dev_max: 0.16385019574267612
        F_dev_max: 0.12065328162144251
        beta_F: 55.327903787514195
      - volume_fraction: 0.7059999999999997
        s_dev_max: 0.18152853399393273
        F_dev_max: 0.1445375523215766
        beta_F: 31.068043795950025
      - volume_fraction: 0.7500000000000001
        s_dev_max: 0.12536030700061832
        F_dev_max: 0.08111727895172281
        beta_F: 68.61944636006814
      - volume_fraction: 0.781
        s_dev_max: 0.12481870870532015
        F_dev_max: 0.06527201300837907
        beta_F: 64.1880584364724
      - volume_fraction: 0.8119999999999998
        s_dev_max: 0.11601490673475101
        F_dev_max: 0.05266118813531627
        beta_F: 26.98243308218321
      s_dev_max_vs_nu:
        at_jamming: 0.19513686184270512
        decay: 2.4082365472512586
        nu_c: 0.658
      F_dev_max_vs_nu:
        at_jamming: 0.17691987300982626
        decay: 5.147945911590594
        nu_c: 0.658
      beta_F_vs_nu:
        at_jamming: 52.9459752198987
        decay: 0.5350595837938426
        nu_c: 0.658
    row_selections:
    - relation: compression branch
      source: results/n2000/mean/compress/w3/unloading.h5
      used: 170
      dropped:
        'not jammed: P* <= 0, C* = 0 or phi_r = 1': 29
        'not in equilibrium: E_kin/E_el > 0.01': 7
    shear_curves:
    - volume_fraction: 0.6909999999999996
      series: 2
      s_dev:
        peak: 0.1931241491459862
        peak_strain: 0.07209089785499288
        plateau: 0.1522802097322639
        plateau_standard_error: 0.0013894931839622104
      F_dev:
        peak: 0.14460356096296134
        peak_strain: 0.10621348319815484
        plateau: 0.11937600301302329
        plateau_standard_error: 0.0007669117552174311
    - volume_fraction: 0.7059999999999997
      series: 2
      s_dev:
        peak: 0.20408292843016437
        peak_strain: 0.09463585512353989
        plateau: 0.13501048608926164
        plateau_standard_error: 0.0009006170540667844
      F_dev:
        peak: 0.1558151199736309
        peak_strain: 0.09551079480092937
        plateau: 0.1048741276463962
        plateau_standard_error: 0.0005824284177870776
    - volume_fraction: 0.7500000000000001
      series: 2
      s_dev:
        peak: 0.15362580181168015
        peak_strain: 0.12368148062907805
        plateau: 0.12606301053815297
        plateau_standard_error: 0.0008431053935239963
      F_dev:
        peak: 0.11552568753997096
        peak_strain: 0.27767067762454195
        plateau: 0.08953801658214856
        plateau_standard_error: 0.000833506860549215
    - volume_fraction: 0.781
      series: 2
      s_dev:
        peak: 0.14517104955787286
        peak_strain: 0.1738563585784242
        plateau: 0.1151242365565108
        plateau_standard_error: 0.0010405644575669077
      F_dev:
        peak: 0.09611371593425666
        peak_strain: 0.15985732374019287
        plateau: 0.06342029103621025
        plateau_standard_error: 0.0007260849483137676
    - volume_fraction: 0.8119999999999998
      series: 2
      s_dev:
        peak: 0.1350057428988144
        peak_strain: 0.13905424225179644
        plateau: 0.10797935859493454
        plateau_standard_error: 0.0007010917850719622
      F_dev:
        peak: 0.06942201655144456
        peak_strain: 0.14955351838046996
        plateau: 0.05067216610645522
        plateau_standard_error: 0.0004118049320253449
  ours:
    model:
      compression:
        nu_c: 0.6647348031064154
        C0: 5.891834843477853
        C1: 8.380157395776953
        alpha: 0.5673024381301984
        phi_c: 0.152019712383503
        phi_v: 17.204230041678613
        g3: 1.2493808954644328
      bulk_modulus:
        p0: 0.04303952464079112
        gamma_p: 0.12303579100819155
        nu_c: 0.6647348031064154
        g3: 1.2493808954644328
        pressure_exponent: 1
      a_I: 0.9038456379734711
      a_II: 1.0348277531763899
      shear_modulus:
        ratio_max: 0.5496007089147159
        fabric_min: 4.149345509202356
        fabric_scale: 2.188648430227064
        g_I: 195.55794906209675
      shear_evolution:
      - volume_fraction: 0.6909999999999996
        s_dev_max: 0.16385019574267612
        F_dev_max: 0.12065328162144251
        beta_F: 55.327903787514195
      - volume_fraction: 0.7059999999999997
        s_dev_max: 0.18152853399393273
        F_dev_max: 0.1445375523215766
        beta_F: 31.068043795950025
      - volume_fraction: 0.7500000000000001
        s_dev_max: 0.12536030700061832
        F_dev_max: 0.08111727895172281
        beta_F: 68.61944636006814
      - volume_fraction: 0.781
        s_dev_max: 0.12481870870532015
        F_dev_max: 0.06527201300837907
        beta_F: 64.1880584364724
      - volume_fraction: 0.8119999999999998
        s_dev_max: 0.11601490673475101
        F_dev_max: 0.05266118813531627
        beta_F: 26.98243308218321
      s_dev_max_vs_nu:
        at_jamming: 0.19038574166582212
        decay: 2.4328854817073973
        nu_c: 0.6647348031064154
      F_dev_max_vs_nu:
        at_jamming: 0.16783919602447844
        decay: 5.200636492381336
        nu_c: 0.6647348031064154
      beta_F_vs_nu:
        at_jamming: 52.6568103701598
        decay: 0.5405360542365112
        nu_c: 0.6647348031064154
    row_selections:
    - relation: compression branch
      source: results/n2000/mean/compress/w3/unloading.h5
      used: 170
      dropped:
        'not jammed: P* <= 0, C* = 0 or phi_r = 1': 29
        'not in equilibrium: E_kin/E_el > 0.01': 7
    shear_curves:
    - volume_fraction: 0.6909999999999996
      series: 2
      s_dev:
        peak: 0.1931241491459862
        peak_strain: 0.07209089785499288
        plateau: 0.1522802097322639
        plateau_standard_error: 0.0013894931839622104
      F_dev:
        peak: 0.14460356096296134
        peak_strain: 0.10621348319815484
        plateau: 0.11937600301302329
        plateau_standard_error: 0.0007669117552174311
    - volume_fraction: 0.7059999999999997
      series: 2
      s_dev:
        peak: 0.20408292843016437
        peak_strain: 0.09463585512353989
        plateau: 0.13501048608926164
        plateau_standard_error: 0.0009006170540667844
      F_dev:
        peak: 0.1558151199736309
        peak_strain: 0.09551079480092937
        plateau: 0.1048741276463962
        plateau_standard_error: 0.0005824284177870776
    - volume_fraction: 0.7500000000000001
      series: 2
      s_dev:
        peak: 0.15362580181168015
        peak_strain: 0.12368148062907805
        plateau: 0.12606301053815297
        plateau_standard_error: 0.0008431053935239963
      F_dev:
        peak: 0.11552568753997096
        peak_strain: 0.27767067762454195
        plateau: 0.08953801658214856
        plateau_standard_error: 0.000833506860549215
    - volume_fraction: 0.781
      series: 2
      s_dev:
        peak: 0.14517104955787286
        peak_strain: 0.1738563585784242
        plateau: 0.1151242365565108
        plateau_standard_error: 0.0010405644575669077
      F_dev:
        peak: 0.09611371593425666
        peak_strain: 0.15985732374019287
        plateau: 0.06342029103621025
        plateau_standard_error: 0.0007260849483137676
    - volume_fraction: 0.8119999999999998
      series: 2
      s_dev:
        peak: 0.1350057428988144
        peak_strain: 0.13905424225179644
        plateau: 0.10797935859493454
        plateau_standard_error: 0.0007010917850719622
      F_dev:
        peak: 0.06942201655144456
        peak_strain: 0.14955351838046996
        plateau: 0.05067216610645522
        plateau_standard_error: 0.0004118049320253449
  free:
    model:
      compression:
        nu_c: 0.6647348031064154
        C0: 5.891834843477853
        C1: 8.380157395776953
        alpha: 0.5673024381301984
        phi_c: 0.152019712383503
        phi_v: 17.204230041678613
        g3: 1.2493808954644328
      bulk_modulus:
        p0: 0.04402876295359532
        gamma_p: 0.16117131582786895
        nu_c: 0.6676697257590121
        g3: 1.2493808954644328
        pressure_exponent: 1
      a_I: 0.805973294493981
      a_II: 0.9282009428676985
      shear_modulus:
        ratio_max: 0.6036817945752212
        fabric_min: 3.7161185735172175
        fabric_scale: 3.0468549892665227
        g_I: 183.34438822429996
      shear_evolution:
      - volume_fraction: 0.6909999999999996
        s_dev_max: 0.15547782518390374
        F_dev_max: 0.11897270462030599
        beta_F: 54.84854989879035
      - volume_fraction: 0.7059999999999997
        s_dev_max: 0.14094380753845212
        F_dev_max: 0.11140989214571181
        beta_F: 66.36831242695267
      - volume_fraction: 0.7500000000000001
        s_dev_max: 0.12044013599547557
        F_dev_max: 0.08552051901373152
        beta_F: 45.038207453765985
      - volume_fraction: 0.781
        s_dev_max: 0.11812512088935245
        F_dev_max: 0.07502710134588678
        beta_F: 37.423085198588296
      - volume_fraction: 0.8119999999999998
        s_dev_max: 0.10686090016720565
        F_dev_max: 0.05060611955741505
        beta_F: 60.52440076735943
      - volume_fraction: 0.691
        s_dev_max: 0.1523683794517689
        F_dev_max: 0.11744044318140393
        beta_F: 63.195246741505144
      - volume_fraction: 0.7060000000000001
        s_dev_max: 0.14672737459899488
        F_dev_max: 0.1149012850974994
        beta_F: 73.54586793923299
      - volume_fraction: 0.7500000000000001
        s_dev_max: 0.12975266200365176
        F_dev_max: 0.08381062385126939
        beta_F: 65.94760561001146
      - volume_fraction: 0.7810000000000001
        s_dev_max: 0.11749119872925243
        F_dev_max: 0.059473940976303596
        beta_F: 129.10580417793855
      - volume_fraction: 0.812
        s_dev_max: 0.11259428954405744
        F_dev_max: 0.05456380454627452
        beta_F: 20.237219366095655
      s_dev_max_vs_nu:
        at_jamming: 0.16169009271287949
        decay: 1.8753608547416356
        nu_c: 0.6676697257590121
      F_dev_max_vs_nu:
        at_jamming: 0.1415008898107508
        decay: 4.378212618610486
        nu_c: 0.6676697257590121
      beta_F_vs_nu:
        at_jamming: 68.10564311659351
        decay: 0.8436790281902317
        nu_c: 0.6676697257590121
    row_selections:
    - relation: compression branch
      source: results/n2000/mean/compress/w3/unloading.h5
      used: 170
      dropped:
        'not jammed: P* <= 0, C* = 0 or phi_r = 1': 29
        'not in equilibrium: E_kin/E_el > 0.01': 7
fits:
- calibration: paper
  name: compression_branch
  equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0
    + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
  data: 'results/n2000/mean/compress/w3/unloading.h5 (branch: unloading), 170 rows
    used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1001.7246953370004
  iterations: 5
  parameters:
    p0:
      value: 0.04011282745481654
      standard_error: 2.2649310670634224e-05
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
    gamma_p:
      value: -0.057466433086160236
      standard_error: 0.003622464101876927
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
    nu_c:
      value: 0.6647348031063949
      standard_error: 7.328365188172642e-06
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
    C0:
      value: 5.891834843527852
      standard_error: 0.014396808258780529
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
    C1:
      value: 8.38015739587388
      standard_error: 0.030040978790119955
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
    alpha:
      value: 0.5673024381458365
      standard_error: 0.004307533372388801
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
    phi_c:
      value: 0.15201971238364906
      standard_error: 0.00235479469805327
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
    phi_v:
      value: 17.204230041681903
      standard_error: 0.1152834328461609
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946193
      reduced_chi2: 1.827848854455732
      flag: ok
- calibration: paper
  name: bulk_modulus
  equation: Eq. (B), nu_c = 0.658 (the paper's) and g3 = 1.22 held
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 33.255917705035564
  iterations: 1
  parameters:
    p0:
      value: 0.039826158912548995
      standard_error: 0.00021504031757134338
      n_points: 80
      dof: 78
      r_squared: 0.9944797627779037
      reduced_chi2: 7.569726121217642e-05
      flag: ok
    gamma_p:
      value: 0.03495260812536748
      standard_error: 0.019469849574409878
      n_points: 80
      dof: 78
      r_squared: 0.9944797627779037
      reduced_chi2: 7.569726121217642e-05
      flag: ok
- calibration: paper
  name: first_anisotropy_modulus
  equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.9038456379734711
      standard_error: 0.03239587070113078
      n_points: 80
      dof: 79
      r_squared: 0.6804762359598109
      reduced_chi2: 8.475286143404618e-05
      flag: ok
- calibration: paper
  name: second_anisotropy_modulus
  equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 1.0348277531763899
      standard_error: 0.0299005765674815
      n_points: 80
      dof: 79
      r_squared: 0.7463082184500165
      reduced_chi2: 7.219949860690373e-05
      flag: ok
- calibration: paper
  name: first_anisotropy_modulus_magnitude
  equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.805973294493981
      standard_error: 0.0338891425365856
      n_points: 80
      dof: 79
      r_squared: 0.5749962923476473
      reduced_chi2: 0.00011273114677969669
      flag: ok
- calibration: paper
  name: second_anisotropy_modulus_magnitude
  equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 0.9282009428676985
      standard_error: 0.03133662685760535
      n_points: 80
      dof: 79
      r_squared: 0.6613122622162726
      reduced_chi2: 9.638895159665922e-05
      flag: ok
- calibration: paper
  name: octahedral_shear_modulus
  equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.01072 held (the
    jamming fabric)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 59.724823862936574
  iterations: 5
  parameters:
    ratio_max:
      value: 0.559901095523536
      standard_error: 0.02976987944823368
      n_points: 80
      dof: 77
      r_squared: 0.5966485134724728
      reduced_chi2: 0.0031604364997135296
      flag: ok
    fabric_scale:
      value: 2.4041875381435243
      standard_error: 0.2728759023722944
      n_points: 80
      dof: 77
      r_squared: 0.5966485134724728
      reduced_chi2: 0.0031604364997135296
      flag: ok
    g_I:
      value: 194.49201609235502
      standard_error: 34.74546830436392
      n_points: 80
      dof: 77
      r_squared: 0.5966485134724728
      reduced_chi2: 0.0031604364997135296
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.691/series.h5, results/n2000/r2/shear/w3/nu0.691/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6909999999999996
  condition_number: 9.639878103937141
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.16385019574267612
      standard_error: 0.0014652023179837857
      n_points: 115
      dof: 112
      r_squared: 0.9220325871889227
      reduced_chi2: 0.00010973899884177182
      flag: ok
    s_dev_initial:
      value: 0.015273143104060001
      standard_error: 0.004762688411044212
      n_points: 115
      dof: 112
      r_squared: 0.9220325871889227
      reduced_chi2: 0.00010973899884177182
      flag: ok
    beta_s:
      value: 70.91486472817725
      standard_error: 4.235223262046078
      n_points: 115
      dof: 112
      r_squared: 0.9220325871889227
      reduced_chi2: 0.00010973899884177182
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.691/series.h5, results/n2000/r2/shear/w3/nu0.691/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6909999999999996
  condition_number: 13.169425618389546
  iterations: 4
  parameters:
    F_dev_max:
      value: 0.12065328162144251
      standard_error: 0.0012710835980268957
      n_points: 115
      dof: 112
      r_squared: 0.9433694387259638
      reduced_chi2: 5.8438139762750755e-05
      flag: ok
    F_dev_initial:
      value: -0.0011950676556669595
      standard_error: 0.00320310686837331
      n_points: 115
      dof: 112
      r_squared: 0.9433694387259638
      reduced_chi2: 5.8438139762750755e-05
      flag: ok
    beta_F:
      value: 55.327903787514195
      standard_error: 2.952228285010889
      n_points: 115
      dof: 112
      r_squared: 0.9433694387259638
      reduced_chi2: 5.8438139762750755e-05
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.706/series.h5, results/n2000/r2/shear/w3/nu0.706/series.h5
    (mean of 2 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999997
  condition_number: 31.929655676346034
  iterations: 7
  parameters:
    s_dev_max:
      value: 0.18152853399393273
      standard_error: 0.0031203526082600914
      n_points: 116
      dof: 113
      r_squared: 0.9394648388303022
      reduced_chi2: 0.00012098261300816826
      flag: ok
    s_dev_initial:
      value: 0.021196994722416946
      standard_error: 0.00393924926033682
      n_points: 116
      dof: 113
      r_squared: 0.9394648388303022
      reduced_chi2: 0.00012098261300816826
      flag: ok
    beta_s:
      value: 34.01681652357353
      standard_error: 2.3238859037687636
      n_points: 116
      dof: 113
      r_squared: 0.9394648388303022
      reduced_chi2: 0.00012098261300816826
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.706/series.h5, results/n2000/r2/shear/w3/nu0.706/series.h5
    (mean of 2 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999997
  condition_number: 39.370364938296184
  iterations: 7
  parameters:
    F_dev_max:
      value: 0.1445375523215766
      standard_error: 0.003196072167263783
      n_points: 116
      dof: 113
      r_squared: 0.917326244660414
      reduced_chi2: 9.757864512555766e-05
      flag: ok
    F_dev_initial:
      value: 0.02248899726548155
      standard_error: 0.0034618746457704343
      n_points: 116
      dof: 113
      r_squared: 0.917326244660414
      reduced_chi2: 9.757864512555766e-05
      flag: ok
    beta_F:
      value: 31.068043795950025
      standard_error: 2.6548738695731577
      n_points: 116
      dof: 113
      r_squared: 0.917326244660414
      reduced_chi2: 9.757864512555766e-05
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.75/series.h5, results/n2000/r2/shear/w3/nu0.75/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7500000000000001
  condition_number: 11.913713916265715
  iterations: 12
  parameters:
    s_dev_max:
      value: 0.12536030700061832
      standard_error: 0.0015200295995843468
      n_points: 115
      dof: 112
      r_squared: 0.9020203005054055
      reduced_chi2: 9.324693218542958e-05
      flag: ok
    s_dev_initial:
      value: 0.009555736790240276
      standard_error: 0.004123691063023514
      n_points: 115
      dof: 112
      r_squared: 0.9020203005054055
      reduced_chi2: 9.324693218542958e-05
      flag: ok
    beta_s:
      value: 59.28775195849543
      standard_error: 4.173973438511875
      n_points: 115
      dof: 112
      r_squared: 0.9020203005054055
      reduced_chi2: 9.324693218542958e-05
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.75/series.h5, results/n2000/r2/shear/w3/nu0.75/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7500000000000001
  condition_number: 9.954526661335255
  iterations: 5
  parameters:
    F_dev_max:
      value: 0.08111727895172281
      standard_error: 0.0009074661787397706
      n_points: 115
      dof: 112
      r_squared: 0.9021577600833597
      reduced_chi2: 4.049427421171459e-05
      flag: ok
    F_dev_initial:
      value: 0.0022088262194355055
      standard_error: 0.0028509794371504526
      n_points: 115
      dof: 112
      r_squared: 0.9021577600833597
      reduced_chi2: 4.049427421171459e-05
      flag: ok
    beta_F:
      value: 68.61944636006814
      standard_error: 4.67072659659412
      n_points: 115
      dof: 112
      r_squared: 0.9021577600833597
      reduced_chi2: 4.049427421171459e-05
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.781/series.h5, results/n2000/r2/shear/w3/nu0.781/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.781
  condition_number: 24.478951335960687
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.12481870870532015
      standard_error: 0.0018666639083151418
      n_points: 115
      dof: 112
      r_squared: 0.9360959185836909
      reduced_chi2: 6.192317458127772e-05
      flag: ok
    s_dev_initial:
      value: 0.011132819595618288
      standard_error: 0.0030446500203721383
      n_points: 115
      dof: 112
      r_squared: 0.9360959185836909
      reduced_chi2: 6.192317458127772e-05
      flag: ok
    beta_s:
      value: 39.324142518383134
      standard_error: 2.5679211933571726
      n_points: 115
      dof: 112
      r_squared: 0.9360959185836909
      reduced_chi2: 6.192317458127772e-05
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.781/series.h5, results/n2000/r2/shear/w3/nu0.781/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.781
  condition_number: 11.120989639972699
  iterations: 7
  parameters:
    F_dev_max:
      value: 0.06527201300837907
      standard_error: 0.0006842869656431997
      n_points: 115
      dof: 112
      r_squared: 0.900355301448287
      reduced_chi2: 2.1206952543172526e-05
      flag: ok
    F_dev_initial:
      value: 0.008656608328859273
      standard_error: 0.0020877054240305685
      n_points: 115
      dof: 112
      r_squared: 0.900355301448287
      reduced_chi2: 2.1206952543172526e-05
      flag: ok
    beta_F:
      value: 64.1880584364724
      standard_error: 4.458189130727952
      n_points: 115
      dof: 112
      r_squared: 0.900355301448287
      reduced_chi2: 2.1206952543172526e-05
      flag: ok
- calibration: paper
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.812/series.h5, results/n2000/r2/shear/w3/nu0.812/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.8119999999999998
  condition_number: 26.535103155042258
  iterations: 4
  parameters:
    s_dev_max:
      value: 0.11601490673475101
      standard_error: 0.001322374333233651
      n_points: 115
      dof: 112
      r_squared: 0.9668561912922384
      reduced_chi2: 2.858722652812154e-05
      flag: ok
    s_dev_initial:
      value: 0.006506050019288843
      standard_error: 0.002080982583148912
      n_points: 115
      dof: 112
      r_squared: 0.9668561912922384
      reduced_chi2: 2.858722652812154e-05
      flag: ok
    beta_s:
      value: 38.028888070843344
      standard_error: 1.7886809811880755
      n_points: 115
      dof: 112
      r_squared: 0.9668561912922384
      reduced_chi2: 2.858722652812154e-05
      flag: ok
- calibration: paper
  name: deviatoric_fabric_evolution
  equation: 'F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole
    series: the rise did not bend, see notes)'
  data: 'results/n2000/r1/shear/w3/nu0.812/series.h5, results/n2000/r2/shear/w3/nu0.812/series.h5
    (mean of 2 series), 402 of 402 rows (the whole series: the rise did not bend,
    see notes)'
  volume_fraction: 0.8119999999999998
  condition_number: 8.684202251118162
  iterations: 13
  parameters:
    F_dev_max:
      value: 0.05266118813531627
      standard_error: 0.00043318756744082347
      n_points: 402
      dof: 399
      r_squared: 0.5759072576119062
      reduced_chi2: 4.368784734940936e-05
      flag: ok
    F_dev_initial:
      value: 0.015528454890743629
      standard_error: 0.0020201507615351787
      n_points: 402
      dof: 399
      r_squared: 0.5759072576119062
      reduced_chi2: 4.368784734940936e-05
      flag: ok
    beta_F:
      value: 26.98243308218321
      standard_error: 2.4050029435530162
      n_points: 402
      dof: 399
      r_squared: 0.5759072576119062
      reduced_chi2: 4.368784734940936e-05
      flag: ok
- calibration: paper
  name: s_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.658
  condition_number: 14.420937849011858
  iterations: 4
  parameters:
    s_dev_max_at_jamming:
      value: 0.19513686184270512
      standard_error: 0.01768070261141411
      n_points: 5
      dof: 3
      r_squared: 0.8110872830907179
      reduced_chi2: 0.00020696916015599563
      flag: ok
    s_dev_max_decay:
      value: 2.4082365472512586
      standard_error: 0.6858632256795205
      n_points: 5
      dof: 3
      r_squared: 0.8110872830907179
      reduced_chi2: 0.00020696916015599563
      flag: ok
- calibration: paper
  name: F_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.658
  condition_number: 13.238125080377232
  iterations: 5
  parameters:
    F_dev_max_at_jamming:
      value: 0.17691987300982626
      standard_error: 0.025997158754971085
      n_points: 5
      dof: 3
      r_squared: 0.8629873585023349
      reduced_chi2: 0.0002721056549422232
      flag: ok
    F_dev_max_decay:
      value: 5.147945911590594
      standard_error: 1.3352847290398204
      n_points: 5
      dof: 3
      r_squared: 0.8629873585023349
      reduced_chi2: 0.0002721056549422232
      flag: ok
- calibration: paper
  name: beta_F_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.658
  condition_number: 16.826376979852576
  iterations: 8
  parameters:
    beta_F_at_jamming:
      value: 52.9459752198987
      standard_error: 22.896760911915603
      n_points: 5
      dof: 3
      r_squared: 0.013015713662016037
      reduced_chi2: 480.8880913959494
      flag: ok
    beta_F_decay:
      value: 0.5350595837938426
      standard_error: 2.913968257428985
      n_points: 5
      dof: 3
      r_squared: 0.013015713662016037
      reduced_chi2: 480.8880913959494
      flag: ok
- calibration: ours
  name: isotropic_fabric_scale
  equation: Eq. (Fveqn)
  data: 'results/n2000/mean/compress/w3/unloading.h5 (branch: unloading), 170 rows
    used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1
  iterations: 0
  parameters:
    g3:
      value: 1.2493808954644328
      standard_error: 0.0007954719521921628
      n_points: 170
      dof: 169
      r_squared: 0.9978886419406213
      reduced_chi2: 0.003977286168117492
      flag: ok
- calibration: ours
  name: compression_branch
  equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0
    + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
  data: 'results/n2000/mean/compress/w3/unloading.h5 (branch: unloading), 170 rows
    used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1001.7246952947878
  iterations: 5
  parameters:
    p0:
      value: 0.04107885269280012
      standard_error: 2.319476724745678e-05
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    gamma_p:
      value: -0.05746643307147165
      standard_error: 0.0036224640958035835
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    nu_c:
      value: 0.6647348031064154
      standard_error: 7.328365193677164e-06
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    C0:
      value: 5.891834843477853
      standard_error: 0.014396808259493335
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    C1:
      value: 8.380157395776953
      standard_error: 0.030040978784183436
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    alpha:
      value: 0.5673024381301984
      standard_error: 0.0043075333721345095
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    phi_c:
      value: 0.152019712383503
      standard_error: 0.0023547946980897825
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    phi_v:
      value: 17.204230041678613
      standard_error: 0.11528343284686642
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
- calibration: ours
  name: bulk_modulus
  equation: Eq. (B), nu_c = 0.664735 (the compression branch's) and g3 = 1.24938 held
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 28.652310986961286
  iterations: 1
  parameters:
    p0:
      value: 0.04303952464079112
      standard_error: 0.000210044439572429
      n_points: 80
      dof: 78
      r_squared: 0.9948144613634671
      reduced_chi2: 7.110764572295032e-05
      flag: ok
    gamma_p:
      value: 0.12303579100819155
      standard_error: 0.018093103027028278
      n_points: 80
      dof: 78
      r_squared: 0.9948144613634671
      reduced_chi2: 7.110764572295032e-05
      flag: ok
- calibration: ours
  name: first_anisotropy_modulus
  equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.9038456379734711
      standard_error: 0.03239587070113078
      n_points: 80
      dof: 79
      r_squared: 0.6804762359598109
      reduced_chi2: 8.475286143404618e-05
      flag: ok
- calibration: ours
  name: second_anisotropy_modulus
  equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 1.0348277531763899
      standard_error: 0.0299005765674815
      n_points: 80
      dof: 79
      r_squared: 0.7463082184500165
      reduced_chi2: 7.219949860690373e-05
      flag: ok
- calibration: ours
  name: first_anisotropy_modulus_magnitude
  equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.805973294493981
      standard_error: 0.0338891425365856
      n_points: 80
      dof: 79
      r_squared: 0.5749962923476473
      reduced_chi2: 0.00011273114677969669
      flag: ok
- calibration: ours
  name: second_anisotropy_modulus_magnitude
  equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 0.9282009428676985
      standard_error: 0.03133662685760535
      n_points: 80
      dof: 79
      r_squared: 0.6613122622162726
      reduced_chi2: 9.638895159665922e-05
      flag: ok
- calibration: ours
  name: octahedral_shear_modulus
  equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.14935 held (the
    jamming fabric)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 50.043742717974666
  iterations: 5
  parameters:
    ratio_max:
      value: 0.5496007089147159
      standard_error: 0.027095878038839342
      n_points: 80
      dof: 77
      r_squared: 0.5959596070983038
      reduced_chi2: 0.003165834384492766
      flag: ok
    fabric_scale:
      value: 2.188648430227064
      standard_error: 0.23673177495579784
      n_points: 80
      dof: 77
      r_squared: 0.5959596070983038
      reduced_chi2: 0.003165834384492766
      flag: ok
    g_I:
      value: 195.55794906209675
      standard_error: 34.803147340452306
      n_points: 80
      dof: 77
      r_squared: 0.5959596070983038
      reduced_chi2: 0.003165834384492766
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.691/series.h5, results/n2000/r2/shear/w3/nu0.691/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6909999999999996
  condition_number: 9.639878103937141
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.16385019574267612
      standard_error: 0.0014652023179837857
      n_points: 115
      dof: 112
      r_squared: 0.9220325871889227
      reduced_chi2: 0.00010973899884177182
      flag: ok
    s_dev_initial:
      value: 0.015273143104060001
      standard_error: 0.004762688411044212
      n_points: 115
      dof: 112
      r_squared: 0.9220325871889227
      reduced_chi2: 0.00010973899884177182
      flag: ok
    beta_s:
      value: 70.91486472817725
      standard_error: 4.235223262046078
      n_points: 115
      dof: 112
      r_squared: 0.9220325871889227
      reduced_chi2: 0.00010973899884177182
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.691/series.h5, results/n2000/r2/shear/w3/nu0.691/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.6909999999999996
  condition_number: 13.169425618389546
  iterations: 4
  parameters:
    F_dev_max:
      value: 0.12065328162144251
      standard_error: 0.0012710835980268957
      n_points: 115
      dof: 112
      r_squared: 0.9433694387259638
      reduced_chi2: 5.8438139762750755e-05
      flag: ok
    F_dev_initial:
      value: -0.0011950676556669595
      standard_error: 0.00320310686837331
      n_points: 115
      dof: 112
      r_squared: 0.9433694387259638
      reduced_chi2: 5.8438139762750755e-05
      flag: ok
    beta_F:
      value: 55.327903787514195
      standard_error: 2.952228285010889
      n_points: 115
      dof: 112
      r_squared: 0.9433694387259638
      reduced_chi2: 5.8438139762750755e-05
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.706/series.h5, results/n2000/r2/shear/w3/nu0.706/series.h5
    (mean of 2 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999997
  condition_number: 31.929655676346034
  iterations: 7
  parameters:
    s_dev_max:
      value: 0.18152853399393273
      standard_error: 0.0031203526082600914
      n_points: 116
      dof: 113
      r_squared: 0.9394648388303022
      reduced_chi2: 0.00012098261300816826
      flag: ok
    s_dev_initial:
      value: 0.021196994722416946
      standard_error: 0.00393924926033682
      n_points: 116
      dof: 113
      r_squared: 0.9394648388303022
      reduced_chi2: 0.00012098261300816826
      flag: ok
    beta_s:
      value: 34.01681652357353
      standard_error: 2.3238859037687636
      n_points: 116
      dof: 113
      r_squared: 0.9394648388303022
      reduced_chi2: 0.00012098261300816826
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.706/series.h5, results/n2000/r2/shear/w3/nu0.706/series.h5
    (mean of 2 series), 116 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7059999999999997
  condition_number: 39.370364938296184
  iterations: 7
  parameters:
    F_dev_max:
      value: 0.1445375523215766
      standard_error: 0.003196072167263783
      n_points: 116
      dof: 113
      r_squared: 0.917326244660414
      reduced_chi2: 9.757864512555766e-05
      flag: ok
    F_dev_initial:
      value: 0.02248899726548155
      standard_error: 0.0034618746457704343
      n_points: 116
      dof: 113
      r_squared: 0.917326244660414
      reduced_chi2: 9.757864512555766e-05
      flag: ok
    beta_F:
      value: 31.068043795950025
      standard_error: 2.6548738695731577
      n_points: 116
      dof: 113
      r_squared: 0.917326244660414
      reduced_chi2: 9.757864512555766e-05
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.75/series.h5, results/n2000/r2/shear/w3/nu0.75/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7500000000000001
  condition_number: 11.913713916265715
  iterations: 12
  parameters:
    s_dev_max:
      value: 0.12536030700061832
      standard_error: 0.0015200295995843468
      n_points: 115
      dof: 112
      r_squared: 0.9020203005054055
      reduced_chi2: 9.324693218542958e-05
      flag: ok
    s_dev_initial:
      value: 0.009555736790240276
      standard_error: 0.004123691063023514
      n_points: 115
      dof: 112
      r_squared: 0.9020203005054055
      reduced_chi2: 9.324693218542958e-05
      flag: ok
    beta_s:
      value: 59.28775195849543
      standard_error: 4.173973438511875
      n_points: 115
      dof: 112
      r_squared: 0.9020203005054055
      reduced_chi2: 9.324693218542958e-05
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.75/series.h5, results/n2000/r2/shear/w3/nu0.75/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.7500000000000001
  condition_number: 9.954526661335255
  iterations: 5
  parameters:
    F_dev_max:
      value: 0.08111727895172281
      standard_error: 0.0009074661787397706
      n_points: 115
      dof: 112
      r_squared: 0.9021577600833597
      reduced_chi2: 4.049427421171459e-05
      flag: ok
    F_dev_initial:
      value: 0.0022088262194355055
      standard_error: 0.0028509794371504526
      n_points: 115
      dof: 112
      r_squared: 0.9021577600833597
      reduced_chi2: 4.049427421171459e-05
      flag: ok
    beta_F:
      value: 68.61944636006814
      standard_error: 4.67072659659412
      n_points: 115
      dof: 112
      r_squared: 0.9021577600833597
      reduced_chi2: 4.049427421171459e-05
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.781/series.h5, results/n2000/r2/shear/w3/nu0.781/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.781
  condition_number: 24.478951335960687
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.12481870870532015
      standard_error: 0.0018666639083151418
      n_points: 115
      dof: 112
      r_squared: 0.9360959185836909
      reduced_chi2: 6.192317458127772e-05
      flag: ok
    s_dev_initial:
      value: 0.011132819595618288
      standard_error: 0.0030446500203721383
      n_points: 115
      dof: 112
      r_squared: 0.9360959185836909
      reduced_chi2: 6.192317458127772e-05
      flag: ok
    beta_s:
      value: 39.324142518383134
      standard_error: 2.5679211933571726
      n_points: 115
      dof: 112
      r_squared: 0.9360959185836909
      reduced_chi2: 6.192317458127772e-05
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.781/series.h5, results/n2000/r2/shear/w3/nu0.781/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.781
  condition_number: 11.120989639972699
  iterations: 7
  parameters:
    F_dev_max:
      value: 0.06527201300837907
      standard_error: 0.0006842869656431997
      n_points: 115
      dof: 112
      r_squared: 0.900355301448287
      reduced_chi2: 2.1206952543172526e-05
      flag: ok
    F_dev_initial:
      value: 0.008656608328859273
      standard_error: 0.0020877054240305685
      n_points: 115
      dof: 112
      r_squared: 0.900355301448287
      reduced_chi2: 2.1206952543172526e-05
      flag: ok
    beta_F:
      value: 64.1880584364724
      standard_error: 4.458189130727952
      n_points: 115
      dof: 112
      r_squared: 0.900355301448287
      reduced_chi2: 2.1206952543172526e-05
      flag: ok
- calibration: ours
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise,
    eps_dev <= 0.1)
  data: results/n2000/r1/shear/w3/nu0.812/series.h5, results/n2000/r2/shear/w3/nu0.812/series.h5
    (mean of 2 series), 115 of 402 rows (the rise, eps_dev <= 0.1)
  volume_fraction: 0.8119999999999998
  condition_number: 26.535103155042258
  iterations: 4
  parameters:
    s_dev_max:
      value: 0.11601490673475101
      standard_error: 0.001322374333233651
      n_points: 115
      dof: 112
      r_squared: 0.9668561912922384
      reduced_chi2: 2.858722652812154e-05
      flag: ok
    s_dev_initial:
      value: 0.006506050019288843
      standard_error: 0.002080982583148912
      n_points: 115
      dof: 112
      r_squared: 0.9668561912922384
      reduced_chi2: 2.858722652812154e-05
      flag: ok
    beta_s:
      value: 38.028888070843344
      standard_error: 1.7886809811880755
      n_points: 115
      dof: 112
      r_squared: 0.9668561912922384
      reduced_chi2: 2.858722652812154e-05
      flag: ok
- calibration: ours
  name: deviatoric_fabric_evolution
  equation: 'F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole
    series: the rise did not bend, see notes)'
  data: 'results/n2000/r1/shear/w3/nu0.812/series.h5, results/n2000/r2/shear/w3/nu0.812/series.h5
    (mean of 2 series), 402 of 402 rows (the whole series: the rise did not bend,
    see notes)'
  volume_fraction: 0.8119999999999998
  condition_number: 8.684202251118162
  iterations: 13
  parameters:
    F_dev_max:
      value: 0.05266118813531627
      standard_error: 0.00043318756744082347
      n_points: 402
      dof: 399
      r_squared: 0.5759072576119062
      reduced_chi2: 4.368784734940936e-05
      flag: ok
    F_dev_initial:
      value: 0.015528454890743629
      standard_error: 0.0020201507615351787
      n_points: 402
      dof: 399
      r_squared: 0.5759072576119062
      reduced_chi2: 4.368784734940936e-05
      flag: ok
    beta_F:
      value: 26.98243308218321
      standard_error: 2.4050029435530162
      n_points: 402
      dof: 399
      r_squared: 0.5759072576119062
      reduced_chi2: 4.368784734940936e-05
      flag: ok
- calibration: ours
  name: s_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.664735
  condition_number: 12.284007389045923
  iterations: 4
  parameters:
    s_dev_max_at_jamming:
      value: 0.19038574166582212
      standard_error: 0.016100511106342807
      n_points: 5
      dof: 3
      r_squared: 0.8110872830907179
      reduced_chi2: 0.00020696916015599563
      flag: ok
    s_dev_max_decay:
      value: 2.4328854817073973
      standard_error: 0.6928832161432903
      n_points: 5
      dof: 3
      r_squared: 0.8110872830907179
      reduced_chi2: 0.00020696916015599563
      flag: ok
- calibration: ours
  name: F_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.664735
  condition_number: 10.905974063783987
  iterations: 5
  parameters:
    F_dev_max_at_jamming:
      value: 0.16783919602447844
      standard_error: 0.022721437074962103
      n_points: 5
      dof: 3
      r_squared: 0.8629873585023344
      reduced_chi2: 0.0002721056549422239
      flag: ok
    F_dev_max_decay:
      value: 5.200636492381336
      standard_error: 1.348951719744518
      n_points: 5
      dof: 3
      r_squared: 0.8629873585023344
      reduced_chi2: 0.0002721056549422239
      flag: ok
- calibration: ours
  name: beta_F_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.664735
  condition_number: 14.594378472710366
  iterations: 8
  parameters:
    beta_F_at_jamming:
      value: 52.6568103701598
      standard_error: 21.389623232154953
      n_points: 5
      dof: 3
      r_squared: 0.013015713662016037
      reduced_chi2: 480.8880913959494
      flag: ok
    beta_F_decay:
      value: 0.5405360542365112
      standard_error: 2.943793491448464
      n_points: 5
      dof: 3
      r_squared: 0.013015713662016037
      reduced_chi2: 480.8880913959494
      flag: ok
- calibration: free
  name: isotropic_fabric_scale
  equation: Eq. (Fveqn)
  data: 'results/n2000/mean/compress/w3/unloading.h5 (branch: unloading), 170 rows
    used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1
  iterations: 0
  parameters:
    g3:
      value: 1.2493808954644328
      standard_error: 0.0007954719521921628
      n_points: 170
      dof: 169
      r_squared: 0.9978886419406213
      reduced_chi2: 0.003977286168117492
      flag: ok
- calibration: free
  name: compression_branch
  equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0
    + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
  data: 'results/n2000/mean/compress/w3/unloading.h5 (branch: unloading), 170 rows
    used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 7 left out (not
    in equilibrium: E_kin/E_el > 0.01)'
  condition_number: 1001.7246952947878
  iterations: 5
  parameters:
    p0:
      value: 0.04107885269280012
      standard_error: 2.319476724745678e-05
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    gamma_p:
      value: -0.05746643307147165
      standard_error: 0.0036224640958035835
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    nu_c:
      value: 0.6647348031064154
      standard_error: 7.328365193677164e-06
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    C0:
      value: 5.891834843477853
      standard_error: 0.014396808259493335
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    C1:
      value: 8.380157395776953
      standard_error: 0.030040978784183436
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    alpha:
      value: 0.5673024381301984
      standard_error: 0.0043075333721345095
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    phi_c:
      value: 0.152019712383503
      standard_error: 0.0023547946980897825
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
    phi_v:
      value: 17.204230041678613
      standard_error: 0.11528343284686642
      n_points: 510
      dof: 502
      r_squared: 0.9999919985946192
      reduced_chi2: 1.8278488544406697
      flag: ok
- calibration: free
  name: bulk_modulus
  equation: Eq. (B)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1267.9292418040304
  iterations: 4
  parameters:
    p0:
      value: 0.04402876295359532
      standard_error: 0.001327034598209293
      n_points: 80
      dof: 77
      r_squared: 0.9948514367010641
      reduced_chi2: 7.151750575176713e-05
      flag: ok
    gamma_p:
      value: 0.16117131582786895
      standard_error: 0.053429693894886506
      n_points: 80
      dof: 77
      r_squared: 0.9948514367010641
      reduced_chi2: 7.151750575176713e-05
      flag: ok
    nu_c:
      value: 0.6676697257590121
      standard_error: 0.00388155832007054
      n_points: 80
      dof: 77
      r_squared: 0.9948514367010641
      reduced_chi2: 7.151750575176713e-05
      flag: ok
- calibration: free
  name: first_anisotropy_modulus
  equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_I:
      value: 0.805973294493981
      standard_error: 0.0338891425365856
      n_points: 80
      dof: 79
      r_squared: 0.5749962923476473
      reduced_chi2: 0.00011273114677969669
      flag: ok
- calibration: free
  name: second_anisotropy_modulus
  equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 1
  iterations: 0
  parameters:
    a_II:
      value: 0.9282009428676985
      standard_error: 0.03133662685760535
      n_points: 80
      dof: 79
      r_squared: 0.6613122622162726
      reduced_chi2: 9.638895159665922e-05
      flag: ok
- calibration: free
  name: octahedral_shear_modulus
  equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB)
  data: results/n2000/r1/path/w3/nu0.691.h5, results/n2000/r1/path/w3/nu0.706.h5,
    results/n2000/r1/path/w3/nu0.75.h5, results/n2000/r1/path/w3/nu0.781.h5, results/n2000/r1/path/w3/nu0.812.h5,
    results/n2000/r2/path/w3/nu0.691.h5, results/n2000/r2/path/w3/nu0.706.h5, results/n2000/r2/path/w3/nu0.75.h5,
    results/n2000/r2/path/w3/nu0.781.h5, results/n2000/r2/path/w3/nu0.812.h5 (80 rows)
  condition_number: 2391.8050915392873
  iterations: 8
  parameters:
    ratio_max:
      value: 0.6036817945752212
      standard_error: 0.10977061133203386
      n_points: 80
      dof: 76
      r_squared: 0.5941591377350421
      reduced_chi2: 0.0032217831949261687
      flag: ok
    fabric_min:
      value: 3.7161185735172175
      standard_error: 0.9778361095496038
      n_points: 80
      dof: 76
      r_squared: 0.5941591377350421
      reduced_chi2: 0.0032217831949261687
      flag: ok
    fabric_scale:
      value: 3.0468549892665227
      standard_error: 1.9980294709128137
      n_points: 80
      dof: 76
      r_squared: 0.5941591377350421
      reduced_chi2: 0.0032217831949261687
      flag: ok
    g_I:
      value: 183.34438822429996
      standard_error: 34.05989230463229
      n_points: 80
      dof: 76
      r_squared: 0.5941591377350421
      reduced_chi2: 0.0032217831949261687
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r1/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6909999999999996
  condition_number: 5.581268452302368
  iterations: 12
  parameters:
    s_dev_max:
      value: 0.15547782518390374
      standard_error: 0.000997383254753589
      n_points: 402
      dof: 399
      r_squared: 0.5571086926045268
      reduced_chi2: 0.00034162924012414884
      flag: ok
    s_dev_initial:
      value: 0.006985249868911897
      standard_error: 0.008525815202505364
      n_points: 402
      dof: 399
      r_squared: 0.5571086926045268
      reduced_chi2: 0.00034162924012414884
      flag: ok
    beta_s:
      value: 78.41151527176424
      standard_error: 7.08645363592997
      n_points: 402
      dof: 399
      r_squared: 0.5571086926045268
      reduced_chi2: 0.00034162924012414884
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r1/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.6909999999999996
  condition_number: 6.207380023305201
  iterations: 10
  parameters:
    F_dev_max:
      value: 0.11897270462030599
      standard_error: 0.0009093828447364967
      n_points: 402
      dof: 399
      r_squared: 0.6459225685509397
      reduced_chi2: 0.00026334556833112934
      flag: ok
    F_dev_initial:
      value: -0.01729633630419262
      standard_error: 0.006505383030220997
      n_points: 402
      dof: 399
      r_squared: 0.6459225685509397
      reduced_chi2: 0.00026334556833112934
      flag: ok
    beta_F:
      value: 54.84854989879035
      standard_error: 4.113521831010285
      n_points: 402
      dof: 399
      r_squared: 0.6459225685509397
      reduced_chi2: 0.00026334556833112934
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r1/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999997
  condition_number: 5.660880946486856
  iterations: 24
  parameters:
    s_dev_max:
      value: 0.14094380753845212
      standard_error: 0.0013027904738938968
      n_points: 402
      dof: 399
      r_squared: 0.4245186123466288
      reduced_chi2: 0.0005666982138541258
      flag: ok
    s_dev_initial:
      value: 0.004664628517313064
      standard_error: 0.010128502599903331
      n_points: 402
      dof: 399
      r_squared: 0.4245186123466288
      reduced_chi2: 0.0005666982138541258
      flag: ok
    beta_s:
      value: 67.43642458110457
      standard_error: 7.968442485467684
      n_points: 402
      dof: 399
      r_squared: 0.4245186123466288
      reduced_chi2: 0.0005666982138541258
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r1/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7059999999999997
  condition_number: 5.689706215837466
  iterations: 5
  parameters:
    F_dev_max:
      value: 0.11140989214571181
      standard_error: 0.0010226807681453605
      n_points: 402
      dof: 399
      r_squared: 0.46073641717358227
      reduced_chi2: 0.0003480698755620406
      flag: ok
    F_dev_initial:
      value: -0.0028263528016974166
      standard_error: 0.007890667323944367
      n_points: 402
      dof: 399
      r_squared: 0.46073641717358227
      reduced_chi2: 0.0003480698755620406
      flag: ok
    beta_F:
      value: 66.36831242695267
      standard_error: 7.28622415864517
      n_points: 402
      dof: 399
      r_squared: 0.46073641717358227
      reduced_chi2: 0.0003480698755620406
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r1/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7500000000000001
  condition_number: 6.192631478313621
  iterations: 10
  parameters:
    s_dev_max:
      value: 0.12044013599547557
      standard_error: 0.0008853160965503594
      n_points: 402
      dof: 399
      r_squared: 0.5776128826395139
      reduced_chi2: 0.00024932081170560337
      flag: ok
    s_dev_initial:
      value: 0.005998779945135832
      standard_error: 0.0063013863674425095
      n_points: 402
      dof: 399
      r_squared: 0.5776128826395139
      reduced_chi2: 0.00024932081170560337
      flag: ok
    beta_s:
      value: 54.62867217940522
      standard_error: 4.73328459237189
      n_points: 402
      dof: 399
      r_squared: 0.5776128826395139
      reduced_chi2: 0.00024932081170560337
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r1/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7500000000000001
  condition_number: 6.614564706942568
  iterations: 15
  parameters:
    F_dev_max:
      value: 0.08552051901373152
      standard_error: 0.0007486268378545274
      n_points: 402
      dof: 399
      r_squared: 0.5860117020474449
      reduced_chi2: 0.00016830654480429446
      flag: ok
    F_dev_initial:
      value: -0.003199210345030784
      standard_error: 0.004786235415019542
      n_points: 402
      dof: 399
      r_squared: 0.5860117020474449
      reduced_chi2: 0.00016830654480429446
      flag: ok
    beta_F:
      value: 45.038207453765985
      standard_error: 3.844218634450442
      n_points: 402
      dof: 399
      r_squared: 0.5860117020474449
      reduced_chi2: 0.00016830654480429446
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r1/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.781
  condition_number: 7.465761848088311
  iterations: 7
  parameters:
    s_dev_max:
      value: 0.11812512088935245
      standard_error: 0.0010895025857859092
      n_points: 402
      dof: 399
      r_squared: 0.5627232505482807
      reduced_chi2: 0.00032390157783243227
      flag: ok
    s_dev_initial:
      value: 0.00992764041579089
      standard_error: 0.006128073486043894
      n_points: 402
      dof: 399
      r_squared: 0.5627232505482807
      reduced_chi2: 0.00032390157783243227
      flag: ok
    beta_s:
      value: 35.421279063233115
      standard_error: 3.1888398672459966
      n_points: 402
      dof: 399
      r_squared: 0.5627232505482807
      reduced_chi2: 0.00032390157783243227
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r1/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.781
  condition_number: 7.297185796897005
  iterations: 24
  parameters:
    F_dev_max:
      value: 0.07502710134588678
      standard_error: 0.000918490845491645
      n_points: 402
      dof: 399
      r_squared: 0.3159998351219987
      reduced_chi2: 0.0002360158520060001
      flag: ok
    F_dev_initial:
      value: 0.018509479891892548
      standard_error: 0.0053576416934339515
      n_points: 402
      dof: 399
      r_squared: 0.3159998351219987
      reduced_chi2: 0.0002360158520060001
      flag: ok
    beta_F:
      value: 37.423085198588296
      standard_error: 5.610704860265277
      n_points: 402
      dof: 399
      r_squared: 0.3159998351219987
      reduced_chi2: 0.0002360158520060001
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r1/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8119999999999998
  condition_number: 6.925131461145808
  iterations: 4
  parameters:
    s_dev_max:
      value: 0.10686090016720565
      standard_error: 0.0008455935215863802
      n_points: 402
      dof: 399
      r_squared: 0.608112543826071
      reduced_chi2: 0.0002155726079251694
      flag: ok
    s_dev_initial:
      value: -0.0009100174344448381
      standard_error: 0.005659814591547287
      n_points: 402
      dof: 399
      r_squared: 0.608112543826071
      reduced_chi2: 0.0002155726079251694
      flag: ok
    beta_s:
      value: 45.49944078873451
      standard_error: 3.6974378101594936
      n_points: 402
      dof: 399
      r_squared: 0.608112543826071
      reduced_chi2: 0.0002155726079251694
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r1/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.8119999999999998
  condition_number: 6.384434831325943
  iterations: 94
  parameters:
    F_dev_max:
      value: 0.05060611955741505
      standard_error: 0.0005854194198813498
      n_points: 402
      dof: 399
      r_squared: 0.2849109293364812
      reduced_chi2: 0.00011186986265307958
      flag: ok
    F_dev_initial:
      value: 0.006338667244848012
      standard_error: 0.004623036512099457
      n_points: 402
      dof: 399
      r_squared: 0.2849109293364812
      reduced_chi2: 0.00011186986265307958
      flag: ok
    beta_F:
      value: 60.52440076735943
      standard_error: 9.663617979420547
      n_points: 402
      dof: 399
      r_squared: 0.2849109293364812
      reduced_chi2: 0.00011186986265307958
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r2/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.691
  condition_number: 5.334236262808729
  iterations: 14
  parameters:
    s_dev_max:
      value: 0.1523683794517689
      standard_error: 0.001370350726963133
      n_points: 402
      dof: 399
      r_squared: 0.3161592048167646
      reduced_chi2: 0.0006676443133789444
      flag: ok
    s_dev_initial:
      value: 0.013224910924173413
      standard_error: 0.013196275957135966
      n_points: 402
      dof: 399
      r_squared: 0.3161592048167646
      reduced_chi2: 0.0006676443133789444
      flag: ok
    beta_s:
      value: 98.96688870445813
      standard_error: 14.76902524489056
      n_points: 402
      dof: 399
      r_squared: 0.3161592048167646
      reduced_chi2: 0.0006676443133789444
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r2/shear/w3/nu0.691/series.h5, 402 of 402 rows
  volume_fraction: 0.691
  condition_number: 6.025702631314487
  iterations: 20
  parameters:
    F_dev_max:
      value: 0.11744044318140393
      standard_error: 0.0009451589544391088
      n_points: 402
      dof: 399
      r_squared: 0.4568926343372557
      reduced_chi2: 0.0002943186520509684
      flag: ok
    F_dev_initial:
      value: 0.013353745389603034
      standard_error: 0.007358584580241684
      n_points: 402
      dof: 399
      r_squared: 0.4568926343372557
      reduced_chi2: 0.0002943186520509684
      flag: ok
    beta_F:
      value: 63.195246741505144
      standard_error: 6.968922642524856
      n_points: 402
      dof: 399
      r_squared: 0.4568926343372557
      reduced_chi2: 0.0002943186520509684
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r2/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7060000000000001
  condition_number: 5.991017938427259
  iterations: 13
  parameters:
    s_dev_max:
      value: 0.14672737459899488
      standard_error: 0.0011617308970499065
      n_points: 402
      dof: 399
      r_squared: 0.463917324313438
      reduced_chi2: 0.00046279583521770034
      flag: ok
    s_dev_initial:
      value: -0.0002892605891820357
      standard_error: 0.010426523250548292
      n_points: 402
      dof: 399
      r_squared: 0.463917324313438
      reduced_chi2: 0.00046279583521770034
      flag: ok
    beta_s:
      value: 77.45530802068822
      standard_error: 8.381239105661118
      n_points: 402
      dof: 399
      r_squared: 0.463917324313438
      reduced_chi2: 0.00046279583521770034
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r2/shear/w3/nu0.706/series.h5, 402 of 402 rows
  volume_fraction: 0.7060000000000001
  condition_number: 6.0651405732916395
  iterations: 342
  parameters:
    F_dev_max:
      value: 0.1149012850974994
      standard_error: 0.0008764295364487824
      n_points: 402
      dof: 399
      r_squared: 0.40746503317083616
      reduced_chi2: 0.0002609900021385522
      flag: ok
    F_dev_initial:
      value: 0.018613407675927167
      standard_error: 0.007660077008739202
      n_points: 402
      dof: 399
      r_squared: 0.40746503317083616
      reduced_chi2: 0.0002609900021385522
      flag: ok
    beta_F:
      value: 73.54586793923299
      standard_error: 8.929093409202745
      n_points: 402
      dof: 399
      r_squared: 0.40746503317083616
      reduced_chi2: 0.0002609900021385522
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r2/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7500000000000001
  condition_number: 5.8583743912876605
  iterations: 8
  parameters:
    s_dev_max:
      value: 0.12975266200365176
      standard_error: 0.000967139507456691
      n_points: 402
      dof: 399
      r_squared: 0.4989579238219456
      reduced_chi2: 0.00031112606370308117
      flag: ok
    s_dev_initial:
      value: 0.011936138075775333
      standard_error: 0.007614067018931756
      n_points: 402
      dof: 399
      r_squared: 0.4989579238219456
      reduced_chi2: 0.00031112606370308117
      flag: ok
    beta_s:
      value: 66.1322272755941
      standard_error: 6.710849498508735
      n_points: 402
      dof: 399
      r_squared: 0.4989579238219456
      reduced_chi2: 0.00031112606370308117
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r2/shear/w3/nu0.75/series.h5, 402 of 402 rows
  volume_fraction: 0.7500000000000001
  condition_number: 5.863219074240457
  iterations: 12
  parameters:
    F_dev_max:
      value: 0.08381062385126939
      standard_error: 0.0008564122025699993
      n_points: 402
      dof: 399
      r_squared: 0.2739259728644642
      reduced_chi2: 0.00024382136784601428
      flag: ok
    F_dev_initial:
      value: 0.01968617257386055
      standard_error: 0.006732995132164778
      n_points: 402
      dof: 399
      r_squared: 0.2739259728644642
      reduced_chi2: 0.00024382136784601428
      flag: ok
    beta_F:
      value: 65.94760561001146
      standard_error: 10.872495909447558
      n_points: 402
      dof: 399
      r_squared: 0.2739259728644642
      reduced_chi2: 0.00024382136784601428
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r2/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7810000000000001
  condition_number: 5.9796855158323305
  iterations: 10
  parameters:
    s_dev_max:
      value: 0.11749119872925243
      standard_error: 0.0007305854572830033
      n_points: 402
      dof: 399
      r_squared: 0.6245653805061044
      reduced_chi2: 0.00017679058128081438
      flag: ok
    s_dev_initial:
      value: 0.0029480804173462865
      standard_error: 0.0057574876239421076
      n_points: 402
      dof: 399
      r_squared: 0.6245653805061044
      reduced_chi2: 0.00017679058128081438
      flag: ok
    beta_s:
      value: 64.77266542152938
      standard_error: 5.079553481354338
      n_points: 402
      dof: 399
      r_squared: 0.6245653805061044
      reduced_chi2: 0.00017679058128081438
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r2/shear/w3/nu0.781/series.h5, 402 of 402 rows
  volume_fraction: 0.7810000000000001
  condition_number: 4.969359062601284
  iterations: 4
  parameters:
    F_dev_max:
      value: 0.059473940976303596
      standard_error: 0.000539664794683438
      n_points: 402
      dof: 399
      r_squared: 0.40459345374381483
      reduced_chi2: 0.00010666892354553203
      flag: ok
    F_dev_initial:
      value: -0.015349588692909859
      standard_error: 0.005800335934410248
      n_points: 402
      dof: 399
      r_squared: 0.40459345374381483
      reduced_chi2: 0.00010666892354553203
      flag: ok
    beta_F:
      value: 129.10580417793855
      standard_error: 15.984832311872639
      n_points: 402
      dof: 399
      r_squared: 0.40459345374381483
      reduced_chi2: 0.00010666892354553203
      flag: ok
- calibration: free
  name: stress_ratio_evolution
  equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
  data: results/n2000/r2/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.812
  condition_number: 6.493041312010205
  iterations: 14
  parameters:
    s_dev_max:
      value: 0.11259428954405744
      standard_error: 0.0006820006324206699
      n_points: 402
      dof: 399
      r_squared: 0.7030134806802657
      reduced_chi2: 0.00014139588187546672
      flag: ok
    s_dev_initial:
      value: 0.006138524771788517
      standard_error: 0.0044362251882289075
      n_points: 402
      dof: 399
      r_squared: 0.7030134806802657
      reduced_chi2: 0.00014139588187546672
      flag: ok
    beta_s:
      value: 46.74651856078798
      standard_error: 3.084482500023592
      n_points: 402
      dof: 399
      r_squared: 0.7030134806802657
      reduced_chi2: 0.00014139588187546672
      flag: ok
- calibration: free
  name: deviatoric_fabric_evolution
  equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
  data: results/n2000/r2/shear/w3/nu0.812/series.h5, 402 of 402 rows
  volume_fraction: 0.812
  condition_number: 10.547729224611745
  iterations: 17
  parameters:
    F_dev_max:
      value: 0.05456380454627452
      standard_error: 0.0005972544666002378
      n_points: 402
      dof: 399
      r_squared: 0.5683584769031718
      reduced_chi2: 6.38265658461072e-05
      flag: ok
    F_dev_initial:
      value: 0.014768453908614369
      standard_error: 0.002111185514882774
      n_points: 402
      dof: 399
      r_squared: 0.5683584769031718
      reduced_chi2: 6.38265658461072e-05
      flag: ok
    beta_F:
      value: 20.237219366095655
      standard_error: 1.9056835255981357
      n_points: 402
      dof: 399
      r_squared: 0.5683584769031718
      reduced_chi2: 6.38265658461072e-05
      flag: ok
- calibration: free
  name: s_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.66767
  condition_number: 11.960221571729514
  iterations: 4
  parameters:
    s_dev_max_at_jamming:
      value: 0.16169009271287949
      standard_error: 0.0028972466203319096
      n_points: 10
      dof: 8
      r_squared: 0.954714052409303
      reduced_chi2: 1.5715846136557448e-05
      flag: ok
    s_dev_max_decay:
      value: 1.8753608547416356
      standard_error: 0.1462785917593787
      n_points: 10
      dof: 8
      r_squared: 0.954714052409303
      reduced_chi2: 1.5715846136557448e-05
      flag: ok
- calibration: free
  name: F_dev_max_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.66767
  condition_number: 10.219481289122475
  iterations: 5
  parameters:
    F_dev_max_at_jamming:
      value: 0.1415008898107508
      standard_error: 0.0043040344362026564
      n_points: 10
      dof: 8
      r_squared: 0.9700477305862713
      reduced_chi2: 2.4758985558773145e-05
      flag: ok
    F_dev_max_decay:
      value: 4.378212618610486
      standard_error: 0.2967907884476715
      n_points: 10
      dof: 8
      r_squared: 0.9700477305862713
      reduced_chi2: 2.4758985558773145e-05
      flag: ok
- calibration: free
  name: beta_F_vs_volume_fraction
  equation: q = q_c exp(-b (nu/nu_c - 1))
  data: per-series fits above, nu_c = 0.66767
  condition_number: 13.230712684583844
  iterations: 7
  parameters:
    beta_F_at_jamming:
      value: 68.10564311659351
      standard_error: 20.512229468561546
      n_points: 10
      dof: 8
      r_squared: 0.018125861204845606
      reduced_chi2: 903.367159114949
      flag: ok
    beta_F_decay:
      value: 0.8436790281902317
      standard_error: 2.29780357144466
      n_points: 10
      dof: 8
      r_squared: 0.018125861204845606
      reduced_chi2: 903.367159114949
      flag: ok
notes:
- 'paper: g3 = 1.22 the paper''s (section 4.3, w = 3), not fitted'
- 'paper: results/n2000/r1/shear/w3/nu0.812/series.h5, results/n2000/r2/shear/w3/nu0.812/series.h5
  (mean of 2 series): F_dev over the rise eps_dev <= 0.1 does not determine its saturation
  (beta_F x window = 1.80089, flag ok); fitted over the whole series instead'
- 'ours: results/n2000/r1/shear/w3/nu0.812/series.h5, results/n2000/r2/shear/w3/nu0.812/series.h5
  (mean of 2 series): F_dev over the rise eps_dev <= 0.1 does not determine its saturation
  (beta_F x window = 1.80089, flag ok); fitted over the whole series instead'
realizations:
  count: 2
  seeds:
  - 1
  - 2
  files:
  - results/n2000/r1/fit/params.yaml
  - results/n2000/r2/fit/params.yaml
  model:
    compression:
      nu_c:
        pooled: 0.6647348031063949
        standard_error: 0.000597399507590024
        values:
        - 0.6641484524111951
        - 0.6653432514263752
      C0:
        pooled: 5.891834843527852
        standard_error: 0.012661517865800496
        values:
        - 5.882696743479679
        - 5.90801977921128
      C1:
        pooled: 8.38015739587388
        standard_error: 0.006392744733879851
        values:
        - 8.388553518445814
        - 8.375768028978055
      alpha:
        pooled: 0.5673024381458365
        standard_error: 0.0010430910683341674
        values:
        - 0.56703270758684
        - 0.5691188897235083
      phi_c:
        pooled: 0.15201971238364906
        standard_error: 0.008921665725502348
        values:
        - 0.14262068534213634
        - 0.16046401679314104
      phi_v:
        pooled: 17.204230041681903
        standard_error: 1.3557961116399342
        values:
        - 16.022294368269076
        - 18.733886591548945
      g3:
        pooled: 1.22
        standard_error: 0.0
        values:
        - 1.22
        - 1.22
    bulk_modulus:
      p0:
        pooled: 0.039826158912548995
        standard_error: 0.00019797374056353123
        values:
        - 0.040037397342691544
        - 0.03964144986156448
      gamma_p:
        pooled: 0.03495260812536748
        standard_error: 0.002512349940368072
        values:
        - 0.03237533168621047
        - 0.037400031566946615
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
      g3:
        pooled: 1.22
        standard_error: 0.0
        values:
        - 1.22
        - 1.22
      pressure_exponent:
        pooled: 1.0
        standard_error: 0.0
        values:
        - 1.0
        - 1.0
    a_I:
      pooled: 0.9038456379734711
      standard_error: 0.02124563265759316
      values:
      - 0.8830601716196591
      - 0.9255514369348454
    a_II:
      pooled: 1.0348277531763899
      standard_error: 0.02992572565650908
      values:
      - 1.0055501988775082
      - 1.0654016501905264
    shear_modulus:
      ratio_max:
        pooled: 0.559901095523536
        standard_error: 0.04226792251249456
        values:
        - 0.5231529861817497
        - 0.6076888312067388
      fabric_min:
        pooled: 4.010717245224589
        standard_error: 0.033598439332780616
        values:
        - 4.048882620717973
        - 3.9816857420524117
      fabric_scale:
        pooled: 2.4041875381435243
        standard_error: 0.4190415751603791
        values:
        - 2.026531198889807
        - 2.8646143492105653
      g_I:
        pooled: 194.49201609235502
        standard_error: 6.279954548765857
        values:
        - 189.92957209998178
        - 202.4894811975135
    shear_evolution:
    - volume_fraction: 0.6909999999999996
      s_dev_max:
        pooled: 0.16385019574267612
        standard_error: 0.0038685189676622984
        values:
        - 0.16808172231620375
        - 0.16034468438087915
      F_dev_max:
        pooled: 0.12065328162144251
        standard_error: 0.00828834156704348
        values:
        - 0.11159087932965679
        - 0.12816756246374375
      beta_F:
        pooled: 55.327903787514195
        standard_error: 11.230989621458498
        values:
        - 70.86193392748447
        - 48.399954684567476
    - volume_fraction: 0.7059999999999997
      s_dev_max:
        pooled: 0.18152853399393273
        standard_error: 0.011787651671266023
        values:
        - 0.19800892291049257
        - 0.17443361956796052
      F_dev_max:
        pooled: 0.1445375523215766
        standard_error: 0.009240263786549794
        values:
        - 0.16090698641280662
        - 0.14242645883970703
      beta_F:
        pooled: 31.068043795950025
        standard_error: 9.086455279264854
        values:
        - 20.17173438150884
        - 38.34464494003855
    - volume_fraction: 0.7500000000000001
      s_dev_max:
        pooled: 0.12536030700061832
        standard_error: 0.006235104848070654
        values:
        - 0.13531920565091757
        - 0.12284899595477626
      F_dev_max:
        pooled: 0.08111727895172281
        standard_error: 0.0022389929629784487
        values:
        - 0.07876676101443345
        - 0.08324474694039034
      beta_F:
        pooled: 68.61944636006814
        standard_error: 1.2570073342234949
        values:
        - 70.56022081022248
        - 68.04620614177549
    - volume_fraction: 0.781
      s_dev_max:
        pooled: 0.12481870870532015
        standard_error: 0.003283059924092633
        values:
        - 0.13055326682053053
        - 0.12398714697234527
      F_dev_max:
        pooled: 0.06527201300837907
        standard_error: 0.009208462695558294
        values:
        - 0.07502710134588678
        - 0.056610175954770185
      beta_F:
        pooled: 64.1880584364724
        standard_error: 54.94848962100611
        values:
        - 37.423085198588296
        - 147.32006444060053
    - volume_fraction: 0.8119999999999998
      s_dev_max:
        pooled: 0.11601490673475101
        standard_error: 0.009245673429083695
        values:
        - 0.10820435184517624
        - 0.12669569870334363
      F_dev_max:
        pooled: 0.05266118813531627
        standard_error: 0.005438098235142817
        values:
        - 0.043687608075988885
        - 0.05456380454627452
      beta_F:
        pooled: 26.98243308218321
        standard_error: 93.94723769326181
        values:
        - 208.1316947526193
        - 20.237219366095655
    s_dev_max_vs_nu:
      at_jamming:
        pooled: 0.19513686184270512
        standard_error: 0.01536764025500166
        values:
        - 0.21303659318878077
        - 0.18230131267877744
      decay:
        pooled: 2.4082365472512586
        standard_error: 0.44211483852608946
        values:
        - 2.7924792558631135
        - 1.9082495788109346
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
    F_dev_max_vs_nu:
      at_jamming:
        pooled: 0.17691987300982626
        standard_error: 0.003352544168743587
        values:
        - 0.17987191898126628
        - 0.18657700731875346
      decay:
        pooled: 5.147945911590594
        standard_error: 0.2236344130997101
        values:
        - 5.163730339078555
        - 5.610999165277975
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
    beta_F_vs_nu:
      at_jamming:
        pooled: 52.9459752198987
        standard_error: 23.630616655029996
        values:
        - 5.364647368540102
        - 52.62588067860009
      decay:
        pooled: 0.5350595837938426
        standard_error: 6.901857297589631
        values:
        - -15.26279230506577
        - -1.4590777098865073
      nu_c:
        pooled: 0.658
        standard_error: 0.0
        values:
        - 0.658
        - 0.658
