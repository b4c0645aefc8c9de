format: anisogran-model-parameters
format_version: 1
tool: fit
tool_version: 0.1.0
command_line: build/bin/fit --compression results/paper_table1_seed2/compress/w3/unloading.h5 --moduli results/paper_table1_seed2/path/w3/nu0.691.h5 results/paper_table1_seed2/path/w3/nu0.706.h5 results/paper_table1_seed2/path/w3/nu0.75.h5 results/paper_table1_seed2/path/w3/nu0.781.h5 results/paper_table1_seed2/path/w3/nu0.812.h5 --shear results/paper_table1_seed2/shear/w3/nu0.691/series.h5 results/paper_table1_seed2/shear/w3/nu0.706/series.h5 results/paper_table1_seed2/shear/w3/nu0.75/series.h5 results/paper_table1_seed2/shear/w3/nu0.781/series.h5 results/paper_table1_seed2/shear/w3/nu0.812/series.h5 --plateau-strain-from 0.2 --scene config/scenes/paper.yaml --out results/paper_table1_seed2/fit/params.yaml --out-h5 results/paper_table1_seed2/fit/params.h5 --table results/paper_table1_seed2/fit/table
created: 2026-12-24T08:55:04Z
parent_sha256:
  config/scenes/paper.yaml: d2274005782d74094d1fd92fc8e9964b61bba18487a542d63746b550bf25327a
  results/paper_table1_seed2/compress/w3/unloading.h5: 540afd0345a03b79097335cce8efedf9fe1d3bb1445b646fa92df0e608b82a86
  results/paper_table1_seed2/path/w3/nu0.691.h5: 485db624c9e316284a5d54b45a33e411b93000ac449a12f1f08764f33b0f0d9c
  results/paper_table1_seed2/path/w3/nu0.706.h5: 8f8eb6f181938962d04421f50535b1c37529ba86bd170918b6254d7b16c7bcb0
  results/paper_table1_seed2/path/w3/nu0.75.h5: 8a2541ee9484b4447870c4d5ff12b302ea51c72d323ac6093d4a45841eefa69f
  results/paper_table1_seed2/path/w3/nu0.781.h5: c349a03f48e4dc39e36ad345e40e9c7251aad168a7cd101a3df252273b7e4e4f
  results/paper_table1_seed2/path/w3/nu0.812.h5: 0c2fd22d2bab50f7d349d4fa7147141042d660eec1a8dec064cab93e5e4b73f1
  results/paper_table1_seed2/shear/w3/nu0.691/series.h5: 535c54b70c93b22e4879c169bf8e538003eb4814d6ddea9ac4b04f9d6c0f99d2
  results/paper_table1_seed2/shear/w3/nu0.706/series.h5: ba92affac2259d24f65583fb84db49dfd71d666e3d3a312084d38382e7787e5a
  results/paper_table1_seed2/shear/w3/nu0.75/series.h5: 21cde7a720a664e0323d9a61b2a6a8274fa66007363e70e7fb5d0ea56ce9e470
  results/paper_table1_seed2/shear/w3/nu0.781/series.h5: 1f8339b754e5737745db5ef27941e6dab0f163e17d275efbf57f9a283ea7ebe4
  results/paper_table1_seed2/shear/w3/nu0.812/series.h5: 9dfb94d82e9aa36eb37ebf95d869465faba8fb1bf7eb0cf239ab75d92decb6dd
calibration: paper
model:
  compression:
    nu_c: 0.66500376384137472
    C0: 5.8718881015170528
    C1: 8.1006883148368249
    alpha: 0.54601489959692984
    phi_c: 0.1357497644555333
    phi_v: 16.086276937642744
    g3: 1.22
  bulk_modulus:
    p0: 0.0403595005518445
    gamma_p: 0.074966537433470912
    nu_c: 0.65800000000000003
    g3: 1.22
    pressure_exponent: 1
  a_I: 1.0062478239773303
  a_II: 1.138728093179058
  shear_modulus:
    ratio_max: 0.52556406133239597
    fabric_min: 4.0738309345240138
    fabric_scale: 1.9555510928307929
    g_I: 192.17484740291485
  shear_evolution:
    - volume_fraction: 0.69099999999999995
      s_dev_max: 0.15731573484691685
      F_dev_max: 0.11666864960677487
      beta_F: 62.002487128804994
    - volume_fraction: 0.70600000000000007
      s_dev_max: 0.15369280217367667
      F_dev_max: 0.11795390448739848
      beta_F: 43.098779595585086
    - volume_fraction: 0.75
      s_dev_max: 0.12770569371850013
      F_dev_max: 0.084636644347080639
      beta_F: 34.669108242718266
    - volume_fraction: 0.78100000000000003
      s_dev_max: 0.11393261300414216
      F_dev_max: 0.070800592095126541
      beta_F: 20.896014036512337
    - volume_fraction: 0.81199999999999972
      s_dev_max: 0.1051680978945483
      F_dev_max: 0.046552999416781614
      beta_F: 26.673747769482297
  s_dev_max_vs_nu:
    at_jamming: 0.17864194391693597
    decay: 2.329485487597406
    nu_c: 0.65800000000000003
  F_dev_max_vs_nu:
    at_jamming: 0.15457752726511279
    decay: 4.5052683496691355
    nu_c: 0.65800000000000003
  beta_F_vs_nu:
    at_jamming: 74.932284909612733
    decay: 5.6335640522961343
    nu_c: 0.65800000000000003
calibrations:
  paper:
    model:
      compression:
        nu_c: 0.66500376384137472
        C0: 5.8718881015170528
        C1: 8.1006883148368249
        alpha: 0.54601489959692984
        phi_c: 0.1357497644555333
        phi_v: 16.086276937642744
        g3: 1.22
      bulk_modulus:
        p0: 0.0403595005518445
        gamma_p: 0.074966537433470912
        nu_c: 0.65800000000000003
        g3: 1.22
        pressure_exponent: 1
      a_I: 1.0062478239773303
      a_II: 1.138728093179058
      shear_modulus:
        ratio_max: 0.52556406133239597
        fabric_min: 4.0738309345240138
        fabric_scale: 1.9555510928307929
        g_I: 192.17484740291485
      shear_evolution:
        - volume_fraction: 0.69099999999999995
          s_dev_max: 0.15731573484691685
          F_dev_max: 0.11666864960677487
          beta_F: 62.002487128804994
        - volume_fraction: 0.70600000000000007
          s_dev_max: 0.15369280217367667
          F_dev_max: 0.11795390448739848
          beta_F: 43.098779595585086
        - volume_fraction: 0.75
          s_dev_max: 0.12770569371850013
          F_dev_max: 0.084636644347080639
          beta_F: 34.669108242718266
        - volume_fraction: 0.78100000000000003
          s_dev_max: 0.11393261300414216
          F_dev_max: 0.070800592095126541
          beta_F: 20.896014036512337
        - volume_fraction: 0.81199999999999972
          s_dev_max: 0.1051680978945483
          F_dev_max: 0.046552999416781614
          beta_F: 26.673747769482297
      s_dev_max_vs_nu:
        at_jamming: 0.17864194391693597
        decay: 2.329485487597406
        nu_c: 0.65800000000000003
      F_dev_max_vs_nu:
        at_jamming: 0.15457752726511279
        decay: 4.5052683496691355
        nu_c: 0.65800000000000003
      beta_F_vs_nu:
        at_jamming: 74.932284909612733
        decay: 5.6335640522961343
        nu_c: 0.65800000000000003
    row_selections:
      - relation: compression branch
        source: results/paper_table1_seed2/compress/w3/unloading.h5
        used: 173
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 30
          "not in equilibrium: E_kin/E_el > 0.01": 8
    shear_curves:
      - volume_fraction: 0.69099999999999995
        series: 1
        s_dev:
          peak: 0.16710576836582819
          peak_strain: 0.048843394535464116
          plateau: 0.14068288187280006
          plateau_standard_error: 0.00091383431493670332
        F_dev:
          peak: 0.13046479490149548
          peak_strain: 0.10746459961661466
          plateau: 0.10833431888994283
          plateau_standard_error: 0.00067082358879226383
      - volume_fraction: 0.70600000000000007
        series: 1
        s_dev:
          peak: 0.16908447363849197
          peak_strain: 0.058187954690813719
          plateau: 0.13336401241840826
          plateau_standard_error: 0.00066066775723226515
        F_dev:
          peak: 0.12555250216615074
          peak_strain: 0.059062901261200305
          plateau: 0.095280865313528237
          plateau_standard_error: 0.00062262852563380196
      - volume_fraction: 0.75
        series: 1
        s_dev:
          peak: 0.13774730378532915
          peak_strain: 0.12407888113355149
          plateau: 0.12294402105866102
          plateau_standard_error: 0.00068710013708744193
        F_dev:
          peak: 0.092682565588091445
          peak_strain: 0.28594384501449793
          plateau: 0.079493267579228352
          plateau_standard_error: 0.00047761455844964201
      - volume_fraction: 0.78100000000000003
        series: 1
        s_dev:
          peak: 0.13518949327232865
          peak_strain: 0.28398926673756819
          plateau: 0.11436976289991398
          plateau_standard_error: 0.00079322015268614506
        F_dev:
          peak: 0.073997153762119836
          peak_strain: 0.33298625063929177
          plateau: 0.063161724130286159
          plateau_standard_error: 0.00047670832598167493
      - volume_fraction: 0.81199999999999972
        series: 1
        s_dev:
          peak: 0.12381816708049249
          peak_strain: 0.19154815333550723
          plateau: 0.10509585985235581
          plateau_standard_error: 0.00056012448444584689
        F_dev:
          peak: 0.06318539895111977
          peak_strain: 0.31929028850548163
          plateau: 0.043680738098040441
          plateau_standard_error: 0.00064514961850077623
  ours:
    model:
      compression:
        nu_c: 0.66500376384842341
        C0: 5.8718880943281588
        C1: 8.1006883028104113
        alpha: 0.54601489744415987
        phi_c: 0.13574976419762699
        phi_v: 16.086276924876923
        g3: 1.2550392507578627
      bulk_modulus:
        p0: 0.043812977633008628
        gamma_p: 0.16127470637043992
        nu_c: 0.66500376384842341
        g3: 1.2550392507578627
        pressure_exponent: 1
      a_I: 1.0062478239773303
      a_II: 1.138728093179058
      shear_modulus:
        ratio_max: 0.51833330759126117
        fabric_min: 4.2354415105836125
        fabric_scale: 1.7653998983587555
        g_I: 194.32226266859396
      shear_evolution:
        - volume_fraction: 0.69099999999999995
          s_dev_max: 0.15731573484691685
          F_dev_max: 0.11666864960677487
          beta_F: 62.002487128804994
        - volume_fraction: 0.70600000000000007
          s_dev_max: 0.15369280217367667
          F_dev_max: 0.11795390448739848
          beta_F: 43.098779595585086
        - volume_fraction: 0.75
          s_dev_max: 0.12770569371850013
          F_dev_max: 0.084636644347080639
          beta_F: 34.669108242718266
        - volume_fraction: 0.78100000000000003
          s_dev_max: 0.11393261300414216
          F_dev_max: 0.070800592095126541
          beta_F: 20.896014036512337
        - volume_fraction: 0.81199999999999972
          s_dev_max: 0.1051680978945483
          F_dev_max: 0.046552999416781614
          beta_F: 26.673747769482297
      s_dev_max_vs_nu:
        at_jamming: 0.17426696478012443
        decay: 2.354280573091299
        nu_c: 0.66500376384842341
      F_dev_max_vs_nu:
        at_jamming: 0.14733981824085846
        decay: 4.5532225072492132
        nu_c: 0.66500376384842341
      beta_F_vs_nu:
        at_jamming: 70.571125997876976
        decay: 5.6935278098171391
        nu_c: 0.66500376384842341
    row_selections:
      - relation: compression branch
        source: results/paper_table1_seed2/compress/w3/unloading.h5
        used: 173
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 30
          "not in equilibrium: E_kin/E_el > 0.01": 8
    shear_curves:
      - volume_fraction: 0.69099999999999995
        series: 1
        s_dev:
          peak: 0.16710576836582819
          peak_strain: 0.048843394535464116
          plateau: 0.14068288187280006
          plateau_standard_error: 0.00091383431493670332
        F_dev:
          peak: 0.13046479490149548
          peak_strain: 0.10746459961661466
          plateau: 0.10833431888994283
          plateau_standard_error: 0.00067082358879226383
      - volume_fraction: 0.70600000000000007
        series: 1
        s_dev:
          peak: 0.16908447363849197
          peak_strain: 0.058187954690813719
          plateau: 0.13336401241840826
          plateau_standard_error: 0.00066066775723226515
        F_dev:
          peak: 0.12555250216615074
          peak_strain: 0.059062901261200305
          plateau: 0.095280865313528237
          plateau_standard_error: 0.00062262852563380196
      - volume_fraction: 0.75
        series: 1
        s_dev:
          peak: 0.13774730378532915
          peak_strain: 0.12407888113355149
          plateau: 0.12294402105866102
          plateau_standard_error: 0.00068710013708744193
        F_dev:
          peak: 0.092682565588091445
          peak_strain: 0.28594384501449793
          plateau: 0.079493267579228352
          plateau_standard_error: 0.00047761455844964201
      - volume_fraction: 0.78100000000000003
        series: 1
        s_dev:
          peak: 0.13518949327232865
          peak_strain: 0.28398926673756819
          plateau: 0.11436976289991398
          plateau_standard_error: 0.00079322015268614506
        F_dev:
          peak: 0.073997153762119836
          peak_strain: 0.33298625063929177
          plateau: 0.063161724130286159
          plateau_standard_error: 0.00047670832598167493
      - volume_fraction: 0.81199999999999972
        series: 1
        s_dev:
          peak: 0.12381816708049249
          peak_strain: 0.19154815333550723
          plateau: 0.10509585985235581
          plateau_standard_error: 0.00056012448444584689
        F_dev:
          peak: 0.06318539895111977
          peak_strain: 0.31929028850548163
          plateau: 0.043680738098040441
          plateau_standard_error: 0.00064514961850077623
  free:
    model:
      compression:
        nu_c: 0.66500376384842341
        C0: 5.8718880943281588
        C1: 8.1006883028104113
        alpha: 0.54601489744415987
        phi_c: 0.13574976419762699
        phi_v: 16.086276924876923
        g3: 1.2550392507578627
      bulk_modulus:
        p0: 0.044633784050001492
        gamma_p: 0.19183867825913986
        nu_c: 0.66749539395046109
        g3: 1.2550392507578627
        pressure_exponent: 1
      a_I: 0.96970670566548856
      a_II: 1.0996123169954555
      shear_modulus:
        ratio_max: 0.52603605104001583
        fabric_min: 4.1668917360857618
        fabric_scale: 1.8712854913159733
        g_I: 191.65920134497478
      shear_evolution:
        - volume_fraction: 0.69099999999999995
          s_dev_max: 0.14455850495670841
          F_dev_max: 0.11090042400052755
          beta_F: 73.210001513999387
        - volume_fraction: 0.70600000000000007
          s_dev_max: 0.13915495241298417
          F_dev_max: 0.10271430492752247
          beta_F: 66.302971581146608
        - volume_fraction: 0.75
          s_dev_max: 0.12294292344726278
          F_dev_max: 0.080246594170397492
          beta_F: 41.003374649343407
        - volume_fraction: 0.78100000000000003
          s_dev_max: 0.11404527803671219
          F_dev_max: 0.062702144507170474
          beta_F: 28.695538508920954
        - volume_fraction: 0.81199999999999972
          s_dev_max: 0.10544535876398412
          F_dev_max: 0.045019015392050755
          beta_F: 29.274482347884955
      s_dev_max_vs_nu:
        at_jamming: 0.15368131996891604
        decay: 1.7558667329601496
        nu_c: 0.66749539395046109
      F_dev_max_vs_nu:
        at_jamming: 0.13265626835624242
        decay: 4.5327652317841496
        nu_c: 0.66749539395046109
      beta_F_vs_nu:
        at_jamming: 91.321436984831152
        decay: 6.0840807270223713
        nu_c: 0.66749539395046109
    row_selections:
      - relation: compression branch
        source: results/paper_table1_seed2/compress/w3/unloading.h5
        used: 173
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 30
          "not in equilibrium: E_kin/E_el > 0.01": 8
fits:
  - calibration: paper
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1_seed2/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1133.1224844232604
    iterations: 5
    parameters:
      p0:
        value: 0.040649086845307818
        standard_error: 3.5054599579428546e-05
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
      gamma_p:
        value: -0.0026320787440532109
        standard_error: 0.0054164144833039711
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
      nu_c:
        value: 0.66500376384137472
        standard_error: 1.1791842474430084e-05
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
      C0:
        value: 5.8718881015170528
        standard_error: 0.027798645932021415
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
      C1:
        value: 8.1006883148368249
        standard_error: 0.048576460011306721
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
      alpha:
        value: 0.54601489959692984
        standard_error: 0.0078025305855995613
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
      phi_c:
        value: 0.1357497644555333
        standard_error: 0.0045646640341295416
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
      phi_v:
        value: 16.086276937642744
        standard_error: 0.24880225731966971
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039139
        reduced_chi2: 4.9557911174052194
        flag: ok
  - calibration: paper
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.658 (the paper's) and g3 = 1.22 held
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 32.534586354156957
    iterations: 1
    parameters:
      p0:
        value: 0.0403595005518445
        standard_error: 0.00015082820788517442
        n_points: 40
        dof: 38
        r_squared: 0.99862602920538834
        reduced_chi2: 1.8532609885666365e-05
        flag: ok
      gamma_p:
        value: 0.074966537433470912
        standard_error: 0.013310242257079642
        n_points: 40
        dof: 38
        r_squared: 0.99862602920538834
        reduced_chi2: 1.8532609885666365e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0062478239773303
        standard_error: 0.028985278159747888
        n_points: 40
        dof: 39
        r_squared: 0.8849005213050114
        reduced_chi2: 2.8153012619943118e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.138728093179058
        standard_error: 0.024345837288658329
        n_points: 40
        dof: 39
        r_squared: 0.92476948875997445
        reduced_chi2: 1.9861834572639046e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.96970670566548856
        standard_error: 0.030991095598623189
        n_points: 40
        dof: 39
        r_squared: 0.85933422965440009
        reduced_chi2: 3.4406456507314483e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.0996123169954555
        standard_error: 0.025534631756506568
        n_points: 40
        dof: 39
        r_squared: 0.91152920315882424
        reduced_chi2: 2.3357442378167643e-05
        flag: ok
  - calibration: paper
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.07383 held (the jamming fabric)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 39.560975702586134
    iterations: 4
    parameters:
      ratio_max:
        value: 0.52556406133239597
        standard_error: 0.013322469266084162
        n_points: 40
        dof: 37
        r_squared: 0.87798864604905635
        reduced_chi2: 0.000519728145769737
        flag: ok
      fabric_scale:
        value: 1.9555510928307929
        standard_error: 0.11952814794019757
        n_points: 40
        dof: 37
        r_squared: 0.87798864604905635
        reduced_chi2: 0.000519728145769737
        flag: ok
      g_I:
        value: 192.17484740291485
        standard_error: 24.390910885595101
        n_points: 40
        dof: 37
        r_squared: 0.87798864604905635
        reduced_chi2: 0.000519728145769737
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999995
    condition_number: 10.874278107071479
    iterations: 12
    parameters:
      s_dev_max:
        value: 0.15731573484691685
        standard_error: 0.0012690396288155465
        n_points: 115
        dof: 112
        r_squared: 0.94936987288229424
        reduced_chi2: 7.5821081885683379e-05
        flag: ok
      s_dev_initial:
        value: 0.0010804286834615125
        standard_error: 0.0040346984931419099
        n_points: 115
        dof: 112
        r_squared: 0.94936987288229424
        reduced_chi2: 7.5821081885683379e-05
        flag: ok
      beta_s:
        value: 66.078369013642202
        standard_error: 3.161324234753661
        n_points: 115
        dof: 112
        r_squared: 0.94936987288229424
        reduced_chi2: 7.5821081885683379e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999995
    condition_number: 11.720046182855295
    iterations: 8
    parameters:
      F_dev_max:
        value: 0.11666864960677487
        standard_error: 0.0009829505512802927
        n_points: 115
        dof: 112
        r_squared: 0.9465846000144551
        reduced_chi2: 4.1763428261322258e-05
        flag: ok
      F_dev_initial:
        value: 0.0056910175841594643
        standard_error: 0.0029267102137190268
        n_points: 115
        dof: 112
        r_squared: 0.9465846000144551
        reduced_chi2: 4.1763428261322258e-05
        flag: ok
      beta_F:
        value: 62.002487128804994
        standard_error: 3.0963256745659256
        n_points: 115
        dof: 112
        r_squared: 0.9465846000144551
        reduced_chi2: 4.1763428261322258e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70600000000000007
    condition_number: 15.833321457252477
    iterations: 7
    parameters:
      s_dev_max:
        value: 0.15369280217367667
        standard_error: 0.0014409114645479977
        n_points: 115
        dof: 112
        r_squared: 0.95898024007805271
        reduced_chi2: 6.131840612633685e-05
        flag: ok
      s_dev_initial:
        value: 0.0080071508630865061
        standard_error: 0.0031961085108673732
        n_points: 115
        dof: 112
        r_squared: 0.95898024007805271
        reduced_chi2: 6.131840612633685e-05
        flag: ok
      beta_s:
        value: 49.43080421269498
        standard_error: 2.3110204634116771
        n_points: 115
        dof: 112
        r_squared: 0.95898024007805271
        reduced_chi2: 6.131840612633685e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70600000000000007
    condition_number: 20.20408049216028
    iterations: 7
    parameters:
      F_dev_max:
        value: 0.11795390448739848
        standard_error: 0.0012441805967605081
        n_points: 115
        dof: 112
        r_squared: 0.95655052006970276
        reduced_chi2: 3.4214033444343603e-05
        flag: ok
      F_dev_initial:
        value: 0.014208896726621512
        standard_error: 0.0022902604905359891
        n_points: 115
        dof: 112
        r_squared: 0.95655052006970276
        reduced_chi2: 3.4214033444343603e-05
        flag: ok
      beta_F:
        value: 43.098779595585086
        standard_error: 2.1981773303235324
        n_points: 115
        dof: 112
        r_squared: 0.95655052006970276
        reduced_chi2: 3.4214033444343603e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 20.044461749508919
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12770569371850013
        standard_error: 0.0012783363936313
        n_points: 115
        dof: 112
        r_squared: 0.96356151966379677
        reduced_chi2: 3.7391149102521882e-05
        flag: ok
      s_dev_initial:
        value: 0.0073903105904782407
        standard_error: 0.0024611043461012505
        n_points: 115
        dof: 112
        r_squared: 0.96356151966379677
        reduced_chi2: 3.7391149102521882e-05
        flag: ok
      beta_s:
        value: 43.717378274263922
        standard_error: 2.0172376422084564
        n_points: 115
        dof: 112
        r_squared: 0.96356151966379677
        reduced_chi2: 3.7391149102521882e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 32.170611328131216
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.084636644347080639
        standard_error: 0.0010201457865158588
        n_points: 115
        dof: 112
        r_squared: 0.97111633786880047
        reduced_chi2: 1.3257661694464877e-05
        flag: ok
      F_dev_initial:
        value: 0.0051349667341880883
        standard_error: 0.0013699404646103672
        n_points: 115
        dof: 112
        r_squared: 0.97111633786880047
        reduced_chi2: 1.3257661694464877e-05
        flag: ok
      beta_F:
        value: 34.669108242718266
        standard_error: 1.6013293277710583
        n_points: 115
        dof: 112
        r_squared: 0.97111633786880047
        reduced_chi2: 1.3257661694464877e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78100000000000003
    condition_number: 22.41917554004408
    iterations: 3
    parameters:
      s_dev_max:
        value: 0.11393261300414216
        standard_error: 0.0012095268222242386
        n_points: 115
        dof: 112
        r_squared: 0.96350448304083125
        reduced_chi2: 2.8675459612170421e-05
        flag: ok
      s_dev_initial:
        value: 0.010168281123408415
        standard_error: 0.0020770101628046732
        n_points: 115
        dof: 112
        r_squared: 0.96350448304083125
        reduced_chi2: 2.8675459612170421e-05
        flag: ok
      beta_s:
        value: 40.939517508490816
        standard_error: 1.9529276936984379
        n_points: 115
        dof: 112
        r_squared: 0.96350448304083125
        reduced_chi2: 2.8675459612170421e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78100000000000003
    condition_number: 110.19972471895979
    iterations: 7
    parameters:
      F_dev_max:
        value: 0.070800592095126541
        standard_error: 0.0026189719604914423
        n_points: 115
        dof: 112
        r_squared: 0.93093448674981572
        reduced_chi2: 1.7112975154715899e-05
        flag: ok
      F_dev_initial:
        value: 0.010558111692829499
        standard_error: 0.0013699971914807561
        n_points: 115
        dof: 112
        r_squared: 0.93093448674981572
        reduced_chi2: 1.7112975154715899e-05
        flag: ok
      beta_F:
        value: 20.896014036512337
        standard_error: 2.1896260814807302
        n_points: 115
        dof: 112
        r_squared: 0.93093448674981572
        reduced_chi2: 1.7112975154715899e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 24.973435622421153
    iterations: 13
    parameters:
      s_dev_max:
        value: 0.1051680978945483
        standard_error: 0.0017737719101535909
        n_points: 115
        dof: 112
        r_squared: 0.92504391252544771
        reduced_chi2: 5.5445336444795094e-05
        flag: ok
      s_dev_initial:
        value: 0.0057827873634477131
        standard_error: 0.0029224743088818702
        n_points: 115
        dof: 112
        r_squared: 0.92504391252544771
        reduced_chi2: 5.5445336444795094e-05
        flag: ok
      beta_s:
        value: 39.165836972280225
        standard_error: 2.7885336103248126
        n_points: 115
        dof: 112
        r_squared: 0.92504391252544771
        reduced_chi2: 5.5445336444795094e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 59.947119059279878
    iterations: 11
    parameters:
      F_dev_max:
        value: 0.046552999416781614
        standard_error: 0.0015138047759737021
        n_points: 115
        dof: 112
        r_squared: 0.90037494641523808
        reduced_chi2: 1.3181576990074327e-05
        flag: ok
      F_dev_initial:
        value: 0.0048298579929587065
        standard_error: 0.0012881881674588662
        n_points: 115
        dof: 112
        r_squared: 0.90037494641523808
        reduced_chi2: 1.3181576990074327e-05
        flag: ok
      beta_F:
        value: 26.673747769482297
        standard_error: 2.8234500146698696
        n_points: 115
        dof: 112
        r_squared: 0.90037494641523808
        reduced_chi2: 1.3181576990074327e-05
        flag: ok
  - calibration: paper
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 14.49241637496424
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.17864194391693597
        standard_error: 0.0030205271289459887
        n_points: 5
        dof: 3
        r_squared: 0.99155332778366356
        reduced_chi2: 6.1247713078414641e-06
        flag: ok
      s_dev_max_decay:
        value: 2.329485487597406
        standard_error: 0.12733751374188343
        n_points: 5
        dof: 3
        r_squared: 0.99155332778366356
        reduced_chi2: 6.1247713078414641e-06
        flag: ok
  - calibration: paper
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 13.305762921253832
    iterations: 6
    parameters:
      F_dev_max_at_jamming:
        value: 0.15457752726511279
        standard_error: 0.011010664256834496
        n_points: 5
        dof: 3
        r_squared: 0.95588191800889355
        reduced_chi2: 5.5027290667621042e-05
        flag: ok
      F_dev_max_decay:
        value: 4.5052683496691355
        standard_error: 0.61999285919455527
        n_points: 5
        dof: 3
        r_squared: 0.95588191800889355
        reduced_chi2: 5.5027290667621042e-05
        flag: ok
  - calibration: paper
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 13.265134887213664
    iterations: 7
    parameters:
      beta_F_at_jamming:
        value: 74.932284909612733
        standard_error: 11.492477622527574
        n_points: 5
        dof: 3
        r_squared: 0.85911448327787765
        reduced_chi2: 48.49406905174002
        flag: ok
      beta_F_decay:
        value: 5.6335640522961343
        standard_error: 1.4393812335236538
        n_points: 5
        dof: 3
        r_squared: 0.85911448327787765
        reduced_chi2: 48.49406905174002
        flag: ok
  - calibration: ours
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/paper_table1_seed2/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2550392507578627
        standard_error: 0.000716516778203601
        n_points: 173
        dof: 172
        r_squared: 0.99817231602260803
        reduced_chi2: 0.0032905771000548384
        flag: ok
  - calibration: ours
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1_seed2/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1133.1224918385144
    iterations: 5
    parameters:
      p0:
        value: 0.041816556994044386
        standard_error: 3.6061392217503707e-05
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      gamma_p:
        value: -0.0026320742090082056
        standard_error: 0.0054164144469493912
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      nu_c:
        value: 0.66500376384842341
        standard_error: 1.1791842532275664e-05
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      C0:
        value: 5.8718880943281588
        standard_error: 0.027798646109679543
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      C1:
        value: 8.1006883028104113
        standard_error: 0.048576459581304347
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      alpha:
        value: 0.54601489744415987
        standard_error: 0.0078025305786170269
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      phi_c:
        value: 0.13574976419762699
        standard_error: 0.0045646640289049188
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      phi_v:
        value: 16.086276924876923
        standard_error: 0.24880225730679681
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
  - calibration: ours
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.665004 (the compression branch's) and g3 = 1.25504 held
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 27.912210519930568
    iterations: 1
    parameters:
      p0:
        value: 0.043812977633008628
        standard_error: 0.0001338765515122363
        n_points: 40
        dof: 38
        r_squared: 0.99893980496402579
        reduced_chi2: 1.4300290138250665e-05
        flag: ok
      gamma_p:
        value: 0.16127470637043992
        standard_error: 0.011225175616285372
        n_points: 40
        dof: 38
        r_squared: 0.99893980496402579
        reduced_chi2: 1.4300290138250665e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0062478239773303
        standard_error: 0.028985278159747888
        n_points: 40
        dof: 39
        r_squared: 0.8849005213050114
        reduced_chi2: 2.8153012619943118e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.138728093179058
        standard_error: 0.024345837288658329
        n_points: 40
        dof: 39
        r_squared: 0.92476948875997445
        reduced_chi2: 1.9861834572639046e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.96970670566548856
        standard_error: 0.030991095598623189
        n_points: 40
        dof: 39
        r_squared: 0.85933422965440009
        reduced_chi2: 3.4406456507314483e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.0996123169954555
        standard_error: 0.025534631756506568
        n_points: 40
        dof: 39
        r_squared: 0.91152920315882424
        reduced_chi2: 2.3357442378167643e-05
        flag: ok
  - calibration: ours
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.23544 held (the jamming fabric)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 33.547826304770908
    iterations: 4
    parameters:
      ratio_max:
        value: 0.51833330759126117
        standard_error: 0.012252931303746939
        n_points: 40
        dof: 37
        r_squared: 0.87828410214888153
        reduced_chi2: 0.00051846960018405125
        flag: ok
      fabric_scale:
        value: 1.7653998983587555
        standard_error: 0.10291398297099454
        n_points: 40
        dof: 37
        r_squared: 0.87828410214888153
        reduced_chi2: 0.00051846960018405125
        flag: ok
      g_I:
        value: 194.32226266859396
        standard_error: 24.392968595643207
        n_points: 40
        dof: 37
        r_squared: 0.87828410214888153
        reduced_chi2: 0.00051846960018405125
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999995
    condition_number: 10.874278107071479
    iterations: 12
    parameters:
      s_dev_max:
        value: 0.15731573484691685
        standard_error: 0.0012690396288155465
        n_points: 115
        dof: 112
        r_squared: 0.94936987288229424
        reduced_chi2: 7.5821081885683379e-05
        flag: ok
      s_dev_initial:
        value: 0.0010804286834615125
        standard_error: 0.0040346984931419099
        n_points: 115
        dof: 112
        r_squared: 0.94936987288229424
        reduced_chi2: 7.5821081885683379e-05
        flag: ok
      beta_s:
        value: 66.078369013642202
        standard_error: 3.161324234753661
        n_points: 115
        dof: 112
        r_squared: 0.94936987288229424
        reduced_chi2: 7.5821081885683379e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999995
    condition_number: 11.720046182855295
    iterations: 8
    parameters:
      F_dev_max:
        value: 0.11666864960677487
        standard_error: 0.0009829505512802927
        n_points: 115
        dof: 112
        r_squared: 0.9465846000144551
        reduced_chi2: 4.1763428261322258e-05
        flag: ok
      F_dev_initial:
        value: 0.0056910175841594643
        standard_error: 0.0029267102137190268
        n_points: 115
        dof: 112
        r_squared: 0.9465846000144551
        reduced_chi2: 4.1763428261322258e-05
        flag: ok
      beta_F:
        value: 62.002487128804994
        standard_error: 3.0963256745659256
        n_points: 115
        dof: 112
        r_squared: 0.9465846000144551
        reduced_chi2: 4.1763428261322258e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70600000000000007
    condition_number: 15.833321457252477
    iterations: 7
    parameters:
      s_dev_max:
        value: 0.15369280217367667
        standard_error: 0.0014409114645479977
        n_points: 115
        dof: 112
        r_squared: 0.95898024007805271
        reduced_chi2: 6.131840612633685e-05
        flag: ok
      s_dev_initial:
        value: 0.0080071508630865061
        standard_error: 0.0031961085108673732
        n_points: 115
        dof: 112
        r_squared: 0.95898024007805271
        reduced_chi2: 6.131840612633685e-05
        flag: ok
      beta_s:
        value: 49.43080421269498
        standard_error: 2.3110204634116771
        n_points: 115
        dof: 112
        r_squared: 0.95898024007805271
        reduced_chi2: 6.131840612633685e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.706/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70600000000000007
    condition_number: 20.20408049216028
    iterations: 7
    parameters:
      F_dev_max:
        value: 0.11795390448739848
        standard_error: 0.0012441805967605081
        n_points: 115
        dof: 112
        r_squared: 0.95655052006970276
        reduced_chi2: 3.4214033444343603e-05
        flag: ok
      F_dev_initial:
        value: 0.014208896726621512
        standard_error: 0.0022902604905359891
        n_points: 115
        dof: 112
        r_squared: 0.95655052006970276
        reduced_chi2: 3.4214033444343603e-05
        flag: ok
      beta_F:
        value: 43.098779595585086
        standard_error: 2.1981773303235324
        n_points: 115
        dof: 112
        r_squared: 0.95655052006970276
        reduced_chi2: 3.4214033444343603e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 20.044461749508919
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12770569371850013
        standard_error: 0.0012783363936313
        n_points: 115
        dof: 112
        r_squared: 0.96356151966379677
        reduced_chi2: 3.7391149102521882e-05
        flag: ok
      s_dev_initial:
        value: 0.0073903105904782407
        standard_error: 0.0024611043461012505
        n_points: 115
        dof: 112
        r_squared: 0.96356151966379677
        reduced_chi2: 3.7391149102521882e-05
        flag: ok
      beta_s:
        value: 43.717378274263922
        standard_error: 2.0172376422084564
        n_points: 115
        dof: 112
        r_squared: 0.96356151966379677
        reduced_chi2: 3.7391149102521882e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75
    condition_number: 32.170611328131216
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.084636644347080639
        standard_error: 0.0010201457865158588
        n_points: 115
        dof: 112
        r_squared: 0.97111633786880047
        reduced_chi2: 1.3257661694464877e-05
        flag: ok
      F_dev_initial:
        value: 0.0051349667341880883
        standard_error: 0.0013699404646103672
        n_points: 115
        dof: 112
        r_squared: 0.97111633786880047
        reduced_chi2: 1.3257661694464877e-05
        flag: ok
      beta_F:
        value: 34.669108242718266
        standard_error: 1.6013293277710583
        n_points: 115
        dof: 112
        r_squared: 0.97111633786880047
        reduced_chi2: 1.3257661694464877e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78100000000000003
    condition_number: 22.41917554004408
    iterations: 3
    parameters:
      s_dev_max:
        value: 0.11393261300414216
        standard_error: 0.0012095268222242386
        n_points: 115
        dof: 112
        r_squared: 0.96350448304083125
        reduced_chi2: 2.8675459612170421e-05
        flag: ok
      s_dev_initial:
        value: 0.010168281123408415
        standard_error: 0.0020770101628046732
        n_points: 115
        dof: 112
        r_squared: 0.96350448304083125
        reduced_chi2: 2.8675459612170421e-05
        flag: ok
      beta_s:
        value: 40.939517508490816
        standard_error: 1.9529276936984379
        n_points: 115
        dof: 112
        r_squared: 0.96350448304083125
        reduced_chi2: 2.8675459612170421e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78100000000000003
    condition_number: 110.19972471895979
    iterations: 7
    parameters:
      F_dev_max:
        value: 0.070800592095126541
        standard_error: 0.0026189719604914423
        n_points: 115
        dof: 112
        r_squared: 0.93093448674981572
        reduced_chi2: 1.7112975154715899e-05
        flag: ok
      F_dev_initial:
        value: 0.010558111692829499
        standard_error: 0.0013699971914807561
        n_points: 115
        dof: 112
        r_squared: 0.93093448674981572
        reduced_chi2: 1.7112975154715899e-05
        flag: ok
      beta_F:
        value: 20.896014036512337
        standard_error: 2.1896260814807302
        n_points: 115
        dof: 112
        r_squared: 0.93093448674981572
        reduced_chi2: 1.7112975154715899e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 24.973435622421153
    iterations: 13
    parameters:
      s_dev_max:
        value: 0.1051680978945483
        standard_error: 0.0017737719101535909
        n_points: 115
        dof: 112
        r_squared: 0.92504391252544771
        reduced_chi2: 5.5445336444795094e-05
        flag: ok
      s_dev_initial:
        value: 0.0057827873634477131
        standard_error: 0.0029224743088818702
        n_points: 115
        dof: 112
        r_squared: 0.92504391252544771
        reduced_chi2: 5.5445336444795094e-05
        flag: ok
      beta_s:
        value: 39.165836972280225
        standard_error: 2.7885336103248126
        n_points: 115
        dof: 112
        r_squared: 0.92504391252544771
        reduced_chi2: 5.5445336444795094e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1_seed2/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81199999999999972
    condition_number: 59.947119059279878
    iterations: 11
    parameters:
      F_dev_max:
        value: 0.046552999416781614
        standard_error: 0.0015138047759737021
        n_points: 115
        dof: 112
        r_squared: 0.90037494641523808
        reduced_chi2: 1.3181576990074327e-05
        flag: ok
      F_dev_initial:
        value: 0.0048298579929587065
        standard_error: 0.0012881881674588662
        n_points: 115
        dof: 112
        r_squared: 0.90037494641523808
        reduced_chi2: 1.3181576990074327e-05
        flag: ok
      beta_F:
        value: 26.673747769482297
        standard_error: 2.8234500146698696
        n_points: 115
        dof: 112
        r_squared: 0.90037494641523808
        reduced_chi2: 1.3181576990074327e-05
        flag: ok
  - calibration: ours
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.665004
    condition_number: 12.273976463023285
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.17426696478012443
        standard_error: 0.0027433044817356152
        n_points: 5
        dof: 3
        r_squared: 0.99155332778366367
        reduced_chi2: 6.1247713078414158e-06
        flag: ok
      s_dev_max_decay:
        value: 2.354280573091299
        standard_error: 0.12869289652399993
        n_points: 5
        dof: 3
        r_squared: 0.99155332778366367
        reduced_chi2: 6.1247713078414158e-06
        flag: ok
  - calibration: ours
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.665004
    condition_number: 10.970263643181813
    iterations: 6
    parameters:
      F_dev_max_at_jamming:
        value: 0.14733981824085846
        standard_error: 0.0096714445129303106
        n_points: 5
        dof: 3
        r_squared: 0.95588191800889377
        reduced_chi2: 5.5027290667620697e-05
        flag: ok
      F_dev_max_decay:
        value: 4.5532225072492132
        standard_error: 0.62659207430028085
        n_points: 5
        dof: 3
        r_squared: 0.95588191800889377
        reduced_chi2: 5.5027290667620697e-05
        flag: ok
  - calibration: ours
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.665004
    condition_number: 10.765572555351918
    iterations: 7
    parameters:
      beta_F_at_jamming:
        value: 70.571125997876976
        standard_error: 9.9093733355826394
        n_points: 5
        dof: 3
        r_squared: 0.85911448327787698
        reduced_chi2: 48.494069051740233
        flag: ok
      beta_F_decay:
        value: 5.6935278098171391
        standard_error: 1.4547020331161444
        n_points: 5
        dof: 3
        r_squared: 0.85911448327787698
        reduced_chi2: 48.494069051740233
        flag: ok
  - calibration: free
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/paper_table1_seed2/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2550392507578627
        standard_error: 0.000716516778203601
        n_points: 173
        dof: 172
        r_squared: 0.99817231602260803
        reduced_chi2: 0.0032905771000548384
        flag: ok
  - calibration: free
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1_seed2/compress/w3/unloading.h5 (branch: unloading), 173 rows used, 30 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 8 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1133.1224918385144
    iterations: 5
    parameters:
      p0:
        value: 0.041816556994044386
        standard_error: 3.6061392217503707e-05
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      gamma_p:
        value: -0.0026320742090082056
        standard_error: 0.0054164144469493912
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      nu_c:
        value: 0.66500376384842341
        standard_error: 1.1791842532275664e-05
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      C0:
        value: 5.8718880943281588
        standard_error: 0.027798646109679543
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      C1:
        value: 8.1006883028104113
        standard_error: 0.048576459581304347
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      alpha:
        value: 0.54601489744415987
        standard_error: 0.0078025305786170269
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      phi_c:
        value: 0.13574976419762699
        standard_error: 0.0045646640289049188
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
      phi_v:
        value: 16.086276924876923
        standard_error: 0.24880225730679681
        n_points: 519
        dof: 511
        r_squared: 0.99997870453039162
        reduced_chi2: 4.9557911174205316
        flag: ok
  - calibration: free
    name: bulk_modulus
    equation: Eq. (B)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1308.0939758146865
    iterations: 5
    parameters:
      p0:
        value: 0.044633784050001492
        standard_error: 0.00086438208043589505
        n_points: 40
        dof: 37
        r_squared: 0.99896500508979191
        reduced_chi2: 1.4337689438422508e-05
        flag: ok
      gamma_p:
        value: 0.19183867825913986
        standard_error: 0.033624889173033697
        n_points: 40
        dof: 37
        r_squared: 0.99896500508979191
        reduced_chi2: 1.4337689438422508e-05
        flag: ok
      nu_c:
        value: 0.66749539395046109
        standard_error: 0.0025897944112020965
        n_points: 40
        dof: 37
        r_squared: 0.99896500508979191
        reduced_chi2: 1.4337689438422508e-05
        flag: ok
  - calibration: free
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.96970670566548856
        standard_error: 0.030991095598623189
        n_points: 40
        dof: 39
        r_squared: 0.85933422965440009
        reduced_chi2: 3.4406456507314483e-05
        flag: ok
  - calibration: free
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.0996123169954555
        standard_error: 0.025534631756506568
        n_points: 40
        dof: 39
        r_squared: 0.91152920315882424
        reduced_chi2: 2.3357442378167643e-05
        flag: ok
  - calibration: free
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB)
    data: results/paper_table1_seed2/path/w3/nu0.691.h5, results/paper_table1_seed2/path/w3/nu0.706.h5, results/paper_table1_seed2/path/w3/nu0.75.h5, results/paper_table1_seed2/path/w3/nu0.781.h5, results/paper_table1_seed2/path/w3/nu0.812.h5 (40 rows)
    condition_number: 859.57599220220288
    iterations: 8
    parameters:
      ratio_max:
        value: 0.52603605104001583
        standard_error: 0.025657925614995514
        n_points: 40
        dof: 36
        r_squared: 0.88078231903058557
        reduced_chi2: 0.00052193435371009707
        flag: ok
      fabric_min:
        value: 4.1668917360857618
        standard_error: 0.46689652460283654
        n_points: 40
        dof: 36
        r_squared: 0.88078231903058557
        reduced_chi2: 0.00052193435371009707
        flag: ok
      fabric_scale:
        value: 1.8712854913159733
        standard_error: 0.57187204610440801
        n_points: 40
        dof: 36
        r_squared: 0.88078231903058557
        reduced_chi2: 0.00052193435371009707
        flag: ok
      g_I:
        value: 191.65920134497478
        standard_error: 24.774637732667504
        n_points: 40
        dof: 36
        r_squared: 0.88078231903058557
        reduced_chi2: 0.00052193435371009707
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69099999999999995
    condition_number: 5.8245422659117825
    iterations: 23
    parameters:
      s_dev_max:
        value: 0.14455850495670841
        standard_error: 0.00063345771476161603
        n_points: 402
        dof: 399
        r_squared: 0.73465444653143208
        reduced_chi2: 0.0001392991444250233
        flag: ok
      s_dev_initial:
        value: -0.0036310033370004942
        standard_error: 0.0058521706877108694
        n_points: 402
        dof: 399
        r_squared: 0.73465444653143208
        reduced_chi2: 0.0001392991444250233
        flag: ok
      beta_s:
        value: 83.504505990471699
        standard_error: 5.0575111494928615
        n_points: 402
        dof: 399
        r_squared: 0.73465444653143208
        reduced_chi2: 0.0001392991444250233
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69099999999999995
    condition_number: 6.0128067011708612
    iterations: 13
    parameters:
      F_dev_max:
        value: 0.11090042400052755
        standard_error: 0.00044543109071613858
        n_points: 402
        dof: 399
        r_squared: 0.7734968441540695
        reduced_chi2: 6.7351715347515069e-05
        flag: ok
      F_dev_initial:
        value: 0.0025893426247650076
        standard_error: 0.0038529075975248816
        n_points: 402
        dof: 399
        r_squared: 0.7734968441540695
        reduced_chi2: 6.7351715347515069e-05
        flag: ok
      beta_F:
        value: 73.210001513999387
        standard_error: 3.9927451399553533
        n_points: 402
        dof: 399
        r_squared: 0.7734968441540695
        reduced_chi2: 6.7351715347515069e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70600000000000007
    condition_number: 5.914374616922653
    iterations: 16
    parameters:
      s_dev_max:
        value: 0.13915495241298417
        standard_error: 0.00057505247490563039
        n_points: 402
        dof: 399
        r_squared: 0.78955044365843075
        reduced_chi2: 0.00011035857007668485
        flag: ok
      s_dev_initial:
        value: 0.0012929216948019549
        standard_error: 0.0046131350725982269
        n_points: 402
        dof: 399
        r_squared: 0.78955044365843075
        reduced_chi2: 0.00011035857007668485
        flag: ok
      beta_s:
        value: 67.162048358706244
        standard_error: 3.5074657064731665
        n_points: 402
        dof: 399
        r_squared: 0.78955044365843075
        reduced_chi2: 0.00011035857007668485
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70600000000000007
    condition_number: 5.9359985688254175
    iterations: 25
    parameters:
      F_dev_max:
        value: 0.10271430492752247
        standard_error: 0.00055832493637860629
        n_points: 402
        dof: 399
        r_squared: 0.65391531962007554
        reduced_chi2: 0.00010375729012584529
        flag: ok
      F_dev_initial:
        value: 0.0083392723602890573
        standard_error: 0.004450049446026688
        n_points: 402
        dof: 399
        r_squared: 0.65391531962007554
        reduced_chi2: 0.00010375729012584529
        flag: ok
      beta_F:
        value: 66.302971581146608
        standard_error: 4.8791468072503754
        n_points: 402
        dof: 399
        r_squared: 0.65391531962007554
        reduced_chi2: 0.00010375729012584529
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.75
    condition_number: 6.6684256052866013
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12294292344726278
        standard_error: 0.00043247502278649614
        n_points: 402
        dof: 399
        r_squared: 0.8672846358947679
        reduced_chi2: 5.7969733792976984e-05
        flag: ok
      s_dev_initial:
        value: 0.0045871345661174451
        standard_error: 0.0030256650590373643
        n_points: 402
        dof: 399
        r_squared: 0.8672846358947679
        reduced_chi2: 5.7969733792976984e-05
        flag: ok
      beta_s:
        value: 49.698914813878204
        standard_error: 1.9660495359600874
        n_points: 402
        dof: 399
        r_squared: 0.8672846358947679
        reduced_chi2: 5.7969733792976984e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.75
    condition_number: 7.104849940076126
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.080246594170397492
        standard_error: 0.00031465130981457248
        n_points: 402
        dof: 399
        r_squared: 0.86805884195017036
        reduced_chi2: 2.8755759542820174e-05
        flag: ok
      F_dev_initial:
        value: 0.0028296846162382391
        standard_error: 0.0019590607128305037
        n_points: 402
        dof: 399
        r_squared: 0.86805884195017036
        reduced_chi2: 2.8755759542820174e-05
        flag: ok
      beta_F:
        value: 41.003374649343407
        standard_error: 1.6234859560304296
        n_points: 402
        dof: 399
        r_squared: 0.86805884195017036
        reduced_chi2: 2.8755759542820174e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78100000000000003
    condition_number: 6.9512463583789996
    iterations: 5
    parameters:
      s_dev_max:
        value: 0.11404527803671219
        standard_error: 0.00048136123854962843
        n_points: 402
        dof: 399
        r_squared: 0.83711428001576549
        reduced_chi2: 6.7515520559887927e-05
        flag: ok
      s_dev_initial:
        value: 0.0096513537981063081
        standard_error: 0.0029686903110294257
        n_points: 402
        dof: 399
        r_squared: 0.83711428001576549
        reduced_chi2: 6.7515520559887927e-05
        flag: ok
      beta_s:
        value: 41.371897268721199
        standard_error: 1.8548652262870258
        n_points: 402
        dof: 399
        r_squared: 0.83711428001576549
        reduced_chi2: 6.7515520559887927e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78100000000000003
    condition_number: 8.217879794713431
    iterations: 3
    parameters:
      F_dev_max:
        value: 0.062702144507170474
        standard_error: 0.00035817684706801922
        n_points: 402
        dof: 399
        r_squared: 0.79705844958225491
        reduced_chi2: 3.114171749070495e-05
        flag: ok
      F_dev_initial:
        value: 0.0086491980189129791
        standard_error: 0.0017237008294932609
        n_points: 402
        dof: 399
        r_squared: 0.79705844958225491
        reduced_chi2: 3.114171749070495e-05
        flag: ok
      beta_F:
        value: 28.695538508920954
        standard_error: 1.4974002423287169
        n_points: 402
        dof: 399
        r_squared: 0.79705844958225491
        reduced_chi2: 3.114171749070495e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81199999999999972
    condition_number: 7.3456314167692867
    iterations: 5
    parameters:
      s_dev_max:
        value: 0.10544535876398412
        standard_error: 0.00044165295537293626
        n_points: 402
        dof: 399
        r_squared: 0.85451841165748765
        reduced_chi2: 5.5147584735874601e-05
        flag: ok
      s_dev_initial:
        value: 0.0064435659798223535
        standard_error: 0.0026518456010396177
        n_points: 402
        dof: 399
        r_squared: 0.85451841165748765
        reduced_chi2: 5.5147584735874601e-05
        flag: ok
      beta_s:
        value: 38.337077067897944
        standard_error: 1.6091854204939062
        n_points: 402
        dof: 399
        r_squared: 0.85451841165748765
        reduced_chi2: 5.5147584735874601e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1_seed2/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81199999999999972
    condition_number: 8.2898078678880207
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.045019015392050755
        standard_error: 0.00042594048606855707
        n_points: 402
        dof: 399
        r_squared: 0.60160889391996741
        reduced_chi2: 4.4617732197129265e-05
        flag: ok
      F_dev_initial:
        value: 0.0042740569035476395
        standard_error: 0.0021157638833913957
        n_points: 402
        dof: 399
        r_squared: 0.60160889391996741
        reduced_chi2: 4.4617732197129265e-05
        flag: ok
      beta_F:
        value: 29.274482347884955
        standard_error: 2.4578940154835416
        n_points: 402
        dof: 399
        r_squared: 0.60160889391996741
        reduced_chi2: 4.4617732197129265e-05
        flag: ok
  - calibration: free
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667495
    condition_number: 12.13889051870694
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.15368131996891604
        standard_error: 0.00052691902802509368
        n_points: 5
        dof: 3
        r_squared: 0.99927601726635862
        reduced_chi2: 2.6286754962060847e-07
        flag: ok
      s_dev_max_decay:
        value: 1.7558667329601496
        standard_error: 0.027709067600970888
        n_points: 5
        dof: 3
        r_squared: 0.99927601726635862
        reduced_chi2: 2.6286754962060847e-07
        flag: ok
  - calibration: free
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667495
    condition_number: 10.214800774907951
    iterations: 5
    parameters:
      F_dev_max_at_jamming:
        value: 0.13265626835624242
        standard_error: 0.0050232127175716193
        n_points: 5
        dof: 3
        r_squared: 0.98356720190920122
        reduced_chi2: 1.6395664890065166e-05
        flag: ok
      F_dev_max_decay:
        value: 4.5327652317841496
        standard_error: 0.37285224670081041
        n_points: 5
        dof: 3
        r_squared: 0.98356720190920122
        reduced_chi2: 1.6395664890065166e-05
        flag: ok
  - calibration: free
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667495
    condition_number: 9.9223410937395613
    iterations: 5
    parameters:
      beta_F_at_jamming:
        value: 91.321436984831152
        standard_error: 5.4071956340500096
        n_points: 5
        dof: 3
        r_squared: 0.97374799922791222
        reduced_chi2: 15.24667848772558
        flag: ok
      beta_F_decay:
        value: 6.0840807270223713
        standard_error: 0.65349038871391829
        n_points: 5
        dof: 3
        r_squared: 0.97374799922791222
        reduced_chi2: 15.24667848772558
        flag: ok
notes:
  - "paper: g3 = 1.22 the paper's (section 4.3, w = 3), not fitted"
